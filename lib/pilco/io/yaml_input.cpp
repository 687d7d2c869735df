#include "pilco/io/yaml_input.hpp"

#include <cstdio>
#include <initializer_list>

#include "pilco/core/error.hpp"

namespace pilco {

namespace {

class TextChecker {
 public:
  TextChecker(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  void run() {
    std::size_t start = 0;
    while (start <= text_.size()) {
      std::size_t end = text_.find('\n', start);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      checkLine(line);
      ++lineNumber_;
      start = end + 1;
    }
  }

 private:
  [[noreturn]] void fail(std::size_t column, const std::string& message) const {
    throw InvalidArgument(source_ + ":" + std::to_string(lineNumber_) + ":" + std::to_string(column + 1) + ": " +
                          message);
  }

  void checkDepth(std::size_t column) const {
    if (blockIndents_.size() + flowDepth_ > kMaxYamlNesting) {
      fail(column, "mappings and lists nested more than " + std::to_string(kMaxYamlNesting) + " levels deep");
    }
  }

  void checkLine(std::string_view line) {
    // YAML text is printable: a control character means a binary or damaged file (and yaml-cpp
    // loops for ever on some NUL bytes).
    for (std::size_t i = 0; i < line.size(); ++i) {
      const auto byte = static_cast<unsigned char>(line[i]);
      if ((byte < 0x20 && byte != '\t') || byte == 0x7f) {
        char code[8];
        std::snprintf(code, sizeof code, "0x%02x", byte);
        fail(i, std::string("a control character (byte ") + code + ") is not allowed in YAML text; is this a binary "
                "or damaged file?");
      }
    }
    std::size_t indent = 0;
    while (indent < line.size() && (line[indent] == ' ' || line[indent] == '\t')) {
      if (line[indent] == '\t') {
        const std::size_t content = line.find_first_not_of(" \t");
        if (content != std::string_view::npos && line[content] != '#') {
          fail(indent, "a tab in the indentation; YAML indents with spaces only");
        }
      }
      ++indent;
    }
    if (indent == line.size() || line[indent] == '#') return;  // blank or comment only
    const bool marker = (line.starts_with("---") || line.starts_with("...")) &&
                        (line.size() == 3 || line[3] == ' ');
    if (marker) {
      // A document start after content begins a second document.
      if (line.starts_with("---") && contentSeen_ && secondDocumentLine_ == 0) secondDocumentLine_ = lineNumber_;
      blockIndents_.clear();
      if (line.size() == 3) return;
    }
    if (!marker) contentSeen_ = true;

    std::size_t i = indent;
    if (flowDepth_ == 0) {
      // Block structure: one level per indentation step, and one per "- " of a nested list.
      while (!blockIndents_.empty() && blockIndents_.back() > indent) blockIndents_.pop_back();
      if (blockIndents_.empty() || blockIndents_.back() < indent) blockIndents_.push_back(indent);
      while (i + 1 < line.size() && line[i] == '-' && line[i + 1] == ' ') {
        i += 2;
        while (i < line.size() && line[i] == ' ') ++i;
        blockIndents_.push_back(i);
      }
      checkDepth(i);
    }

    // Where a new value may begin: at the start of the content, after an indicator and a
    // space ("key: ", "- "), or right after a flow indicator ("[", "{", ",").
    bool valueStart = true;
    for (; i < line.size(); ++i) {
      const char c = line[i];
      if (c == ' ') {
        if (i > 0 && (line[i - 1] == ':' || line[i - 1] == '-' || line[i - 1] == '?')) valueStart = true;
        continue;
      }
      if (c == '#' && (i == 0 || line[i - 1] == ' ')) return;  // a comment to the end of the line
      if (valueStart && (c == '"' || c == '\'')) {
        i = closingQuote(line, i);
        valueStart = false;
        continue;
      }
      if (valueStart && (c == '[' || c == '{')) {
        ++flowDepth_;
        checkDepth(i);
        continue;  // a value may begin right after it
      }
      if (flowDepth_ > 0 && (c == ']' || c == '}')) {
        --flowDepth_;
        valueStart = false;
        continue;
      }
      if (c == ',') {
        // No value begins with ',' (yaml-cpp reads a stream that starts so as empty, or loops).
        if (flowDepth_ == 0 && valueStart) fail(i, "a ',' outside a [...] list or {...} mapping");
        if (flowDepth_ > 0) valueStart = true;
        continue;
      }
      valueStart = false;
    }
  }

  /// The position of the quote that closes the one at `open`, on the same line.
  std::size_t closingQuote(std::string_view line, std::size_t open) const {
    const char quote = line[open];
    for (std::size_t j = open + 1; j < line.size(); ++j) {
      if (quote == '"' && line[j] == '\\') {
        ++j;  // an escaped character
      } else if (line[j] == quote) {
        if (quote == '\'' && j + 1 < line.size() && line[j + 1] == '\'') {
          ++j;  // '' is a quote inside single quotes
        } else {
          return j;
        }
      }
    }
    fail(open, std::string("a quoted value opened here is not closed on its line (missing ") + quote + ")");
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t lineNumber_ = 1;
  std::size_t flowDepth_ = 0;
  std::vector<std::size_t> blockIndents_;
  bool contentSeen_ = false;
  std::size_t secondDocumentLine_ = 0;

 public:
  /// The line where a second document starts, 0 if there is none.
  [[nodiscard]] std::size_t secondDocumentLine() const { return secondDocumentLine_; }
};

}  // namespace

YAML::Node loadYamlDocument(std::string_view text, const std::string& source) {
  TextChecker checker(text, source);
  checker.run();
  if (const std::size_t line = checker.secondDocumentLine(); line > 0) {
    throw InvalidArgument(source + ":" + std::to_string(line) + ":1: a second YAML document; the file holds exactly one");
  }
  try {
    // Load, not LoadAll: yaml-cpp 0.7's LoadAll never returns on some malformed streams (one
    // starting with ','), and a second document has been refused above.
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    std::string where = source;
    if (!e.mark.is_null()) where += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw InvalidArgument(where + ": malformed YAML: " + e.msg);
  }
}

std::string yamlScalarFormProblem(const YAML::Node& scalar, YamlScalarType type) {
  const std::string& tag = scalar.Tag();
  const std::string text = "'" + scalar.Scalar() + "'";
  // Plain (or built in code, without a tag): resolved by what the field expects.
  if (tag == "?" || tag.empty()) return {};
  if (tag == "!") return type == YamlScalarType::text ? std::string() : "the quoted string " + text;
  constexpr std::string_view kCore = "tag:yaml.org,2002:";
  const std::string shown = tag.starts_with(kCore) ? "!!" + tag.substr(kCore.size()) : tag;
  const auto allowed = [&](std::initializer_list<std::string_view> names) {
    for (std::string_view name : names) {
      if (shown.size() == name.size() + 2 && shown.ends_with(name) && shown.starts_with("!!")) return true;
    }
    return false;
  };
  switch (type) {
    case YamlScalarType::number:
      if (allowed({"float", "int"})) return {};
      break;
    case YamlScalarType::integer:
      if (allowed({"int"})) return {};
      break;
    case YamlScalarType::boolean:
      if (allowed({"bool"})) return {};
      break;
    case YamlScalarType::text:
      if (allowed({"str"})) return {};
      break;
  }
  return text + " tagged " + shown;
}

}  // namespace pilco
