#pragma once
// Writing pilco's YAML records (run.yaml, learning_<i>.yaml, an evaluation's summary.yaml):
// yaml-cpp's emitter for the structure, numbers as the shortest text that reads back as exactly
// the same double (appendYamlNumber), and texts quoted whenever a YAML reader could take them
// for anything but a string.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace pilco {

/// Whether `text` written as a plain scalar could read back as something other than that
/// string: empty, a number in any YAML notation, a boolean or null word, or starting with a
/// character that has a meaning in YAML.
bool needsYamlQuotes(std::string_view text);

class YamlWriter {
 public:
  YamlWriter();
  ~YamlWriter();
  YamlWriter(const YamlWriter&) = delete;
  YamlWriter& operator=(const YamlWriter&) = delete;

  /// A "# ..." line before the document (only before the first value).
  YamlWriter& comment(std::string_view text);
  YamlWriter& beginMap();
  YamlWriter& endMap();
  /// `flow`: on one line, as [a, b, c].
  YamlWriter& beginSeq(bool flow = false);
  YamlWriter& endSeq();
  YamlWriter& key(std::string_view name);
  YamlWriter& number(double value);
  YamlWriter& integer(long long value);
  YamlWriter& unsignedInteger(unsigned long long value);
  YamlWriter& text(std::string_view value);
  YamlWriter& boolean(bool value);

  /// key(name) followed by the value.
  YamlWriter& number(std::string_view name, double value) { return key(name).number(value); }
  YamlWriter& integer(std::string_view name, long long value) { return key(name).integer(value); }
  YamlWriter& unsignedInteger(std::string_view name, unsigned long long value) {
    return key(name).unsignedInteger(value);
  }
  YamlWriter& text(std::string_view name, std::string_view value) { return key(name).text(value); }
  YamlWriter& boolean(std::string_view name, bool value) { return key(name).boolean(value); }

  /// The document: the comments, then the values, ending in a newline. Throws InvalidArgument
  /// for an unbalanced structure.
  [[nodiscard]] std::string str() const;

 private:
  struct Emitter;  // yaml-cpp's, kept out of this header
  std::vector<std::string> comments_;
  std::unique_ptr<Emitter> emitter_;
  int depth_ = 0;       ///< open mappings and lists
  bool unmatched_ = false;  ///< an end without its begin
};

}  // namespace pilco
