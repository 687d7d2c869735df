#pragma once
// A JSON text writer for data handed to other programs (the report's embedded data): numbers
// in their shortest round-trip form, NaN and infinities as null (JSON has neither), strings
// escaped so that the text can also sit inside an HTML <script> element ("</" and "<!--" are
// written as "<\/" and "<\!--", U+2028/9 escaped).
//
//   JsonWriter w;
//   w.beginObject().key("name").string("cartpole").key("costs").beginArray();
//   w.number(0.5).number(NAN).endArray().endObject();   // {"name":"cartpole","costs":[0.5,null]}
#include <string>
#include <string_view>
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  /// The key of the next value; only inside an object.
  JsonWriter& key(std::string_view name);
  JsonWriter& string(std::string_view text);
  JsonWriter& number(double value);
  JsonWriter& integer(long long value);
  JsonWriter& boolean(bool value);
  JsonWriter& null();
  /// An array of numbers.
  JsonWriter& numbers(const Vec& values);
  /// An array of strings.
  JsonWriter& strings(const std::vector<std::string>& texts);

  /// The text; throws InvalidArgument while an object or array is still open.
  [[nodiscard]] const std::string& str() const;

 private:
  enum class Scope { Object, Array };
  void beforeValue();
  void close(Scope scope);
  std::string out_;
  std::vector<Scope> scopes_;
  std::vector<bool> first_;  // per open scope: no element written yet
  bool keyPending_ = false;
  bool done_ = false;  // one top-level value written
};

/// `text` as a JSON string literal, quotes included.
[[nodiscard]] std::string jsonQuoted(std::string_view text);

}  // namespace pilco
