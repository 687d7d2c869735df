// The honest answer of a planned subcommand: it says so and exits with its own code.
#include <iostream>

#include "command.hpp"

namespace pilco::app {

int reportNotAvailable(std::string_view name, std::string_view arrivesWith) {
  std::cerr << "pilco " << name << ": not available in this version; it arrives with "
            << arrivesWith << "\n";
  return kNotAvailable;
}

}  // namespace pilco::app
