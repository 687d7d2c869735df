#pragma once
// Text for a POSIX shell: a command line that pilco writes (sweep jobs) or runs (an external
// system's command) must pass paths through unchanged, whatever they contain.
#include <string>

namespace pilco {

/// `text` in single quotes, each ' written as '\''.
[[nodiscard]] inline std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace pilco
