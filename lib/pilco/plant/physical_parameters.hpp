#pragma once
// A plant's physical parameters, declared once per plant: name, member of its Params struct,
// meaning and bound. The plant's constructor checks its parameters against the table, and the
// scenario registry makes the plant block's spec of it (keys, defaults, bounds: `pilco list`,
// the JSON Schema and the loader's checks).
#include <span>
#include <string>

namespace pilco {

enum class ParameterBound {
  Positive,     ///< > 0 and finite
  NonNegative,  ///< >= 0 and finite
};

template <class Params>
struct PhysicalParameter {
  const char* name;
  double Params::*member;
  const char* description;
  ParameterBound bound;
};

/// Whether a value satisfies the bound.
bool withinBound(double value, ParameterBound bound);
/// "positive and finite", "non-negative and finite"
const char* boundText(ParameterBound bound);

/// Throws InvalidArgument "<prefix><name> must be <bound>, got <value>" for the first
/// parameter of `params` outside its bound.
template <class Params>
void checkPhysicalParameters(const Params& params, std::span<const PhysicalParameter<Params>> table,
                             const std::string& prefix);

void throwParameterOutOfBound(const std::string& prefix, const char* name, ParameterBound bound,
                              double value);

template <class Params>
void checkPhysicalParameters(const Params& params, std::span<const PhysicalParameter<Params>> table,
                             const std::string& prefix) {
  for (const auto& p : table) {
    const double value = params.*(p.member);
    if (!withinBound(value, p.bound)) throwParameterOutOfBound(prefix, p.name, p.bound, value);
  }
}

}  // namespace pilco
