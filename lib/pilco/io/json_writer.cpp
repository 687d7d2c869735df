#include "pilco/io/json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "pilco/core/error.hpp"
#include "pilco/io/number_text.hpp"

namespace pilco {

std::string jsonQuoted(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '<':
        // Keeps "</script>" and "<!--" from ending or changing the HTML element around the data.
        out += (i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '!')) ? "<\\" : "<";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buffer;
        } else if (c == '\xE2' && i + 2 < text.size() && text[i + 1] == '\x80' &&
                   (text[i + 2] == '\xA8' || text[i + 2] == '\xA9')) {
          // U+2028 and U+2029 end a line in older JavaScript.
          out += text[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";
          i += 2;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

void JsonWriter::beforeValue() {
  if (scopes_.empty()) {
    if (done_) throw InvalidArgument("JSON writer: a second top-level value");
    done_ = true;
    return;
  }
  if (scopes_.back() == Scope::Object) {
    if (!keyPending_) throw InvalidArgument("JSON writer: a value in an object needs a key");
    keyPending_ = false;
    return;
  }
  if (!first_.back()) out_ += ',';
  first_.back() = false;
}

JsonWriter& JsonWriter::beginObject() {
  beforeValue();
  out_ += '{';
  scopes_.push_back(Scope::Object);
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  beforeValue();
  out_ += '[';
  scopes_.push_back(Scope::Array);
  first_.push_back(true);
  return *this;
}

void JsonWriter::close(Scope scope) {
  if (scopes_.empty() || scopes_.back() != scope || keyPending_)
    throw InvalidArgument("JSON writer: unbalanced end of an object or array");
  out_ += scope == Scope::Object ? '}' : ']';
  scopes_.pop_back();
  first_.pop_back();
}

JsonWriter& JsonWriter::endObject() {
  close(Scope::Object);
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  close(Scope::Array);
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  if (scopes_.empty() || scopes_.back() != Scope::Object || keyPending_)
    throw InvalidArgument("JSON writer: a key outside an object");
  if (!first_.back()) out_ += ',';
  first_.back() = false;
  out_ += jsonQuoted(name);
  out_ += ':';
  keyPending_ = true;
  return *this;
}

JsonWriter& JsonWriter::string(std::string_view text) {
  beforeValue();
  out_ += jsonQuoted(text);
  return *this;
}

JsonWriter& JsonWriter::number(double value) {
  beforeValue();
  if (std::isfinite(value)) {
    appendShortest(out_, value);
  } else {
    out_ += "null";
  }
  return *this;
}

JsonWriter& JsonWriter::integer(long long value) {
  beforeValue();
  out_ += std::to_string(value);
  return *this;
}

JsonWriter& JsonWriter::boolean(bool value) {
  beforeValue();
  out_ += value ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::null() {
  beforeValue();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::numbers(const Vec& values) {
  beginArray();
  for (Index i = 0; i < values.size(); ++i) number(values(i));
  return endArray();
}

JsonWriter& JsonWriter::strings(const std::vector<std::string>& texts) {
  beginArray();
  for (const auto& t : texts) string(t);
  return endArray();
}

const std::string& JsonWriter::str() const {
  if (!scopes_.empty() || !done_) throw InvalidArgument("JSON writer: the text is not complete");
  return out_;
}

}  // namespace pilco
