#pragma once
// Simulation of a plant over one sampling interval with Boost.Odeint's adaptive Dormand-Prince
// 5(4) stepper (the counterpart of the original's ode45), with the control held over the
// interval in one of three ways (the original's plant.ctrl, base/simulate.m):
//   zoh: u(t) = f                                   (zero-order hold)
//   foh: u(t) = a + (f - a) min(t / tau, 1)         (first-order hold, rise time 0 < tau <= dt)
//   lag: u(t) = f + (a - f) exp(-t / tau)           (first-order lag, time constant tau > 0)
// where f is the set-point chosen for this interval and a the control acting at its start.
// For foh and lag the control acting at the end of the interval carries over to the next one.
#include <memory>

#include "pilco/core/types.hpp"
#include "pilco/plant/dynamics.hpp"

namespace pilco {

enum class ControlHold { ZeroOrder, FirstOrder, Lag };

struct SimulatorSettings {
  double dt = 0.1;                     ///< sampling time [s], > 0
  ControlHold hold = ControlHold::ZeroOrder;
  double tau = 0.0;                    ///< foh rise time / lag time constant; 0 means dt
  double relTol = 1e-12;               ///< the original's ode45 RelTol
  double absTol = 1e-12;               ///< and AbsTol
};

class Simulator {
 public:
  /// Throws InvalidArgument on non-positive dt, tolerances, or a tau outside its range.
  Simulator(std::shared_ptr<const Dynamics> dynamics, SimulatorSettings settings);

  [[nodiscard]] const Dynamics& dynamics() const { return *dynamics_; }
  [[nodiscard]] const SimulatorSettings& settings() const { return settings_; }

  /// The ODE state one sampling interval after z. `setpoint` is the control chosen for the
  /// interval; `applied` is the control acting at its start (ignored by zoh) and is replaced
  /// by the control acting at its end. Throws InvalidArgument on wrong sizes or non-finite
  /// input, NumericalError when the integration fails or produces non-finite states.
  [[nodiscard]] Vec step(const Vec& z, const Vec& setpoint, Vec& applied) const;

 private:
  std::shared_ptr<const Dynamics> dynamics_;
  SimulatorSettings settings_;
};

}  // namespace pilco
