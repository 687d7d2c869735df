#include "pilco/io/yaml_writer.hpp"

#include <yaml-cpp/emitter.h>

#include <cctype>

#include "pilco/core/error.hpp"
#include "pilco/io/internal/yaml_text.hpp"

namespace pilco {
namespace {

std::string lowerCase(std::string_view text) {
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

/// Could a YAML 1.1 or 1.2 reader resolve it as a number (decimal, octal, hexadecimal,
/// sexagesimal, .inf, .nan)? All of these start with a digit, or a dot and a digit, after an
/// optional sign, or are the infinity and NaN words.
bool mayReadAsNumber(std::string_view text) {
  const std::string lower = lowerCase(text);
  if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf") return true;
  std::string_view rest = text;
  if (!rest.empty() && (rest.front() == '+' || rest.front() == '-')) rest.remove_prefix(1);
  if (rest.empty()) return false;
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  return digit(rest.front()) || (rest.front() == '.' && rest.size() > 1 && digit(rest[1]));
}

}  // namespace

bool needsYamlQuotes(std::string_view text) {
  return text.empty() || text == "~" || isYamlReservedWord(text) || mayReadAsNumber(text);
}

struct YamlWriter::Emitter {
  YAML::Emitter e;
};

YamlWriter::YamlWriter() : emitter_(std::make_unique<Emitter>()) { emitter_->e.SetIndent(2); }
YamlWriter::~YamlWriter() = default;

YamlWriter& YamlWriter::comment(std::string_view text) {
  comments_.emplace_back(text);
  return *this;
}

YamlWriter& YamlWriter::beginMap() {
  ++depth_;
  emitter_->e << YAML::BeginMap;
  return *this;
}

YamlWriter& YamlWriter::endMap() {
  if (--depth_ < 0) unmatched_ = true;
  emitter_->e << YAML::EndMap;
  return *this;
}

YamlWriter& YamlWriter::beginSeq(bool flow) {
  ++depth_;
  emitter_->e << (flow ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
  return *this;
}

YamlWriter& YamlWriter::endSeq() {
  if (--depth_ < 0) unmatched_ = true;
  emitter_->e << YAML::EndSeq;
  return *this;
}

YamlWriter& YamlWriter::key(std::string_view name) {
  emitter_->e << YAML::Key;
  text(name);
  emitter_->e << YAML::Value;
  return *this;
}

YamlWriter& YamlWriter::number(double value) {
  std::string out;
  appendYamlNumber(out, value);
  emitter_->e << out;  // plain: the number's own text
  return *this;
}

YamlWriter& YamlWriter::integer(long long value) {
  emitter_->e << value;
  return *this;
}

YamlWriter& YamlWriter::unsignedInteger(unsigned long long value) {
  emitter_->e << value;
  return *this;
}

YamlWriter& YamlWriter::text(std::string_view value) {
  const std::string s(value);
  if (needsYamlQuotes(s)) emitter_->e << YAML::DoubleQuoted;
  emitter_->e << s;
  return *this;
}

YamlWriter& YamlWriter::boolean(bool value) {
  emitter_->e << value;  // true, false
  return *this;
}

std::string YamlWriter::str() const {
  if (!emitter_->e.good()) throw InvalidArgument("YAML writer: " + emitter_->e.GetLastError());
  if (unmatched_ || depth_ != 0) throw InvalidArgument("YAML writer: unbalanced mappings or lists");
  std::string out;
  for (const std::string& c : comments_) out += c.empty() ? "#\n" : "# " + c + "\n";
  out += emitter_->e.c_str();
  out += '\n';
  return out;
}

}  // namespace pilco
