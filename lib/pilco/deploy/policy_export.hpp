#pragma once
// A learned policy outside pilco: evaluated at measured states (`pilco act`), or written as a
// dependency-free C99 header for a robot's controller (`pilco export --format c`).
//
// Both take the state in the scenario's indices.state order (what the dynamics model predicts)
// and form the policy inputs as the rollouts do: the state, the sine and cosine of each angle,
// then indices.policy_inputs selected. The control is the policy's control at a known state
// (Policy::control): for a squashed RBF policy, E[sat(v)] for v ~ N(pi(x), 1e-6).
#include <string>

#include "pilco/core/types.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

/// The controls at a state (indices.state order).
[[nodiscard]] Vec controlAtState(const Scenario& scenario, const Policy& policy, const Vec& state);

/// The C99 header: `void <prefix>(const double state[<PREFIX>_STATE_DIM], double
/// control[<PREFIX>_CONTROL_DIM])`, with the state and control names, of a linear or RBF
/// policy, squashed or not. `prefix` must be a C identifier. Throws InvalidArgument for another
/// policy type or a bad prefix.
[[nodiscard]] std::string policyHeaderC(const Scenario& scenario, const Policy& policy, const std::string& prefix,
                                        const std::string& origin);

}  // namespace pilco
