#pragma once
// A plant's physical parameters, declared once per plant: name, member of its Params struct,
// meaning and bound. The plant's constructor checks its parameters against the table, and the
// scenario registry makes the plant block's spec of it (keys, defaults, bounds: `pilco list`,
// the JSON Schema and the loader's checks).
//
// A plant made from such parameters alone describes itself as a PhysicalPlantType in its own
// files (its `type:` name, what it is, the table and how to build it); the scenario registry
// adds it with one line.
#include <memory>
#include <span>
#include <string>
#include <vector>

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

class Dynamics;

/// One key of a plant block that selects a variant of the plant's equations (e.g. the
/// unicycle's `equations`). The first value is the default.
struct PlantVariant {
  const char* key = nullptr;  ///< nullptr: the plant has no variants
  const char* description = "";
  std::vector<std::string> values;
};

/// A plant type built from its physical parameters (and at most one variant key).
template <class Params>
struct PhysicalPlantType {
  const char* name;         ///< the plant block's `type:`
  const char* description;  ///< one line for `pilco list` and the schema
  std::span<const PhysicalParameter<Params>> parameters;
  /// Builds the plant; `variant` is one of variant.values (empty when there is no variant).
  std::shared_ptr<const Dynamics> (*build)(const Params& params, const std::string& variant);
  PlantVariant variant{};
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
