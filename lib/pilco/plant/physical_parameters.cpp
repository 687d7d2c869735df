#include "pilco/plant/physical_parameters.hpp"

#include <cmath>
#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {

bool withinBound(double value, ParameterBound bound) {
  if (!std::isfinite(value)) return false;
  return bound == ParameterBound::Positive ? value > 0.0 : value >= 0.0;
}

const char* boundText(ParameterBound bound) {
  return bound == ParameterBound::Positive ? "positive and finite" : "non-negative and finite";
}

void throwParameterOutOfBound(const std::string& prefix, const char* name, ParameterBound bound,
                              double value) {
  std::ostringstream o;
  o << prefix << name << " must be " << boundText(bound) << ", got " << value;
  throw InvalidArgument(o.str());
}

}  // namespace pilco
