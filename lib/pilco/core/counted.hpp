#pragma once
// Counts in messages, in the right number: "1 iteration", "3 iterations", "1 ODE state".
#include <concepts>
#include <string>
#include <string_view>

namespace pilco {

/// "1 step", "0 steps", "2 steps"; `many` for an irregular plural ("1 entry", "2 entries").
template <std::integral I>
std::string counted(I n, std::string_view one, std::string_view many) {
  return std::to_string(n) + " " + std::string(n == 1 ? one : many);
}
/// A regular plural: the noun with an s.
template <std::integral I>
std::string counted(I n, std::string_view noun) {
  return counted(n, noun, std::string(noun) + "s");
}

}  // namespace pilco
