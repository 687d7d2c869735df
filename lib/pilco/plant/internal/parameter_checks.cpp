#include "pilco/plant/internal/parameter_checks.hpp"

#include <cmath>
#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {

namespace {

void requireParameter(bool ok, const char* owner, const char* name, const char* expected,
                      double value) {
  if (!ok) {
    std::ostringstream o;
    o << owner << ": " << name << " must be " << expected << ", got " << value;
    throw InvalidArgument(o.str());
  }
}

}  // namespace

void requirePositiveParameter(const char* owner, const char* name, double value) {
  requireParameter(std::isfinite(value) && value > 0.0, owner, name, "positive and finite", value);
}

void requireNonNegativeParameter(const char* owner, const char* name, double value) {
  requireParameter(std::isfinite(value) && value >= 0.0, owner, name, "non-negative and finite", value);
}

}  // namespace pilco
