#include "pilco/plant/dynamics.hpp"

#include <algorithm>
#include <string>

#include "pilco/core/error.hpp"

namespace pilco {

namespace {

void requireLength(const char* what, Index actual, Index expected) {
  if (actual != expected) {
    throw InvalidArgument(std::string("dynamics: ") + what + " has " + std::to_string(actual) +
                          " entries, expected " + std::to_string(expected));
  }
}

}  // namespace

void Dynamics::derivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                          Eigen::Ref<Vec> dz) const {
  requireLength("state", z.size(), stateDim());
  requireLength("control", u.size(), controlDim());
  requireLength("state derivative", dz.size(), stateDim());
  doDerivative(z, u, dz);
}

Vec Dynamics::derivative(const Vec& z, const Vec& u) const {
  Vec dz(stateDim());
  derivative(z, u, dz);
  return dz;
}

double Dynamics::energy(const Eigen::Ref<const Vec>& z) const {
  if (!hasEnergy()) throw InvalidArgument("dynamics: this plant defines no mechanical energy");
  requireLength("state", z.size(), stateDim());
  return doEnergy(z);
}

double Dynamics::doEnergy(const Eigen::Ref<const Vec>& /*z*/) const {
  throw InvalidArgument("dynamics: this plant defines no mechanical energy");
}

Vec Dynamics::augment(const Eigen::Ref<const Vec>& z) const {
  requireLength("state", z.size(), stateDim());
  Vec a = doAugment(z);
  if (a.size() != static_cast<Index>(augmentedNames().size())) {
    throw InvalidArgument("dynamics: augment returned the wrong number of variables");
  }
  return a;
}

Vec Dynamics::doAugment(const Eigen::Ref<const Vec>& /*z*/) const { return Vec(0); }

std::vector<Index> angleIndices(const std::vector<std::string>& stateNames, const std::vector<std::string>& angles) {
  std::vector<Index> out;
  for (const auto& a : angles) {
    const auto it = std::find(stateNames.begin(), stateNames.end(), a);
    if (it == stateNames.end()) throw InvalidArgument("angles: '" + a + "' is not one of the state_names");
    out.push_back(static_cast<Index>(it - stateNames.begin()));
  }
  return out;
}

}  // namespace pilco
