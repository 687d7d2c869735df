#include "pilco/plant/simulator.hpp"

#include <boost/numeric/odeint.hpp>

#include <iomanip>
#include <sstream>
#include <string>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"

namespace pilco {
namespace {

namespace odeint = boost::numeric::odeint;
using OdeState = std::vector<double>;

// Trials (accepted or rejected steps) allowed on one piece of an interval before giving up;
// a smooth plant needs a few dozen at the default tolerances.
constexpr long kMaxTrials = 1'000'000;

void requirePositiveSetting(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream o;
    o << "simulator: " << name << " must be positive and finite, got " << value;
    throw InvalidArgument(o.str());
  }
}

bool allFinite(const OdeState& x) {
  for (const double v : x) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Integrates dz/dt = f(z, u(t)) from t0 to t1 in place with the adaptive Dormand-Prince 5(4)
// pair; `control(t, u)` writes the control acting at time t. The last step is shortened to end
// exactly at t1, which is then the time of the returned state.
std::string formatTime(double t) {
  std::ostringstream o;
  o << std::setprecision(6) << t;
  return o.str();
}

template <class Control>
void integrate(const Dynamics& dynamics, const Control& control, OdeState& x, double t0,
               double t1, const SimulatorSettings& s) {
  const auto n = static_cast<Index>(x.size());
  Vec u(dynamics.controlDim());
  auto system = [&dynamics, &control, &u, n](const OdeState& state, OdeState& dxdt, double t) {
    control(t, u);
    const Eigen::Map<const Vec> z(state.data(), n);
    Eigen::Map<Vec> dz(dxdt.data(), n);
    dynamics.derivative(z, u, dz);
  };
  auto stepper = odeint::make_controlled(s.absTol, s.relTol, odeint::runge_kutta_dopri5<OdeState>());

  const double span = t1 - t0;
  if (!(span > 0.0)) return;
  // Steps this short no longer advance the time by more than rounding.
  const double minStep = 16.0 * std::numeric_limits<double>::epsilon() * std::abs(t1);
  double t = t0;
  double h = span / 100.0;  // the controller adapts it within a few trials
  for (long trial = 0;; ++trial) {
    if (trial == kMaxTrials) {
      throw NumericalError("the ODE integrator needed more than " + std::to_string(kMaxTrials) +
                           " steps for one sampling interval at t = " + formatTime(t) +
                           " s: the plant is stiff for its ode_relative_tolerance and "
                           "ode_absolute_tolerance, or its sampling_time is too long");
    }
    const bool last = t + h >= t1;
    if (last) h = t1 - t;
    if (h < minStep) {
      throw NumericalError("the ODE integrator's step fell below the time resolution at t = " + formatTime(t) +
                           " s: the state grows too fast to integrate to the plant's "
                           "ode_relative_tolerance and ode_absolute_tolerance");
    }
    double tTry = t;
    double hTry = h;
    const auto result = stepper.try_step(system, x, tTry, hTry);
    if (result == odeint::success) {
      // A NaN error estimate passes the controller's test, so check the state itself.
      if (!allFinite(x)) {
        throw NumericalError("the plant's state became non-finite at t = " + formatTime(tTry) + " s");
      }
      // A remainder below the time resolution is not worth a step of its own.
      if (last || t1 - tTry <= minStep) return;
      t = tTry;
    }
    h = hTry;
  }
}

}  // namespace

Simulator::Simulator(std::shared_ptr<const Dynamics> dynamics, SimulatorSettings settings)
    : dynamics_(std::move(dynamics)), settings_(settings) {
  if (!dynamics_) throw InvalidArgument("simulator: no dynamics given");
  requirePositiveSetting(settings_.dt, "dt");
  requirePositiveSetting(settings_.relTol, "relTol");
  requirePositiveSetting(settings_.absTol, "absTol");
  if (!std::isfinite(settings_.tau) || settings_.tau < 0.0) {
    std::ostringstream o;
    o << "simulator: tau must be non-negative and finite (0 means dt), got " << settings_.tau;
    throw InvalidArgument(o.str());
  }
  if (settings_.tau == 0.0) settings_.tau = settings_.dt;
  if (settings_.hold == ControlHold::FirstOrder && settings_.tau > settings_.dt) {
    std::ostringstream o;
    o << "simulator: the first-order hold needs a rise time tau <= dt = " << settings_.dt
      << ", got " << settings_.tau;
    throw InvalidArgument(o.str());
  }
}

Vec Simulator::step(const Vec& z, const Vec& setpoint, Vec& applied) const {
  const Dynamics& dyn = *dynamics_;
  const Index nu = dyn.controlDim();
  requireVectorSize(z, dyn.stateDim(), "simulator: state");
  requireFinite(z, "simulator: state");
  requireVectorSize(setpoint, nu, "simulator: set-point");
  requireFinite(setpoint, "simulator: set-point");
  if (settings_.hold != ControlHold::ZeroOrder) {
    requireVectorSize(applied, nu, "simulator: applied control");
    requireFinite(applied, "simulator: applied control");
  }

  const double dt = settings_.dt;
  const double tau = settings_.tau;
  OdeState x(z.data(), z.data() + z.size());
  Vec end;
  switch (settings_.hold) {
    case ControlHold::ZeroOrder: {
      integrate(dyn, [&setpoint](double, Vec& u) { u = setpoint; }, x, 0.0, dt, settings_);
      end = setpoint;
      break;
    }
    case ControlHold::FirstOrder: {
      // u(t) = a + (f - a) min(t / tau, 1) has a kink at tau: integrating the ramp and the
      // constant part separately keeps the stepper from shrinking its steps around it.
      const Vec start = applied;
      const Vec rise = setpoint - start;
      integrate(dyn, [&start, &rise, tau](double t, Vec& u) { u = start + (t / tau) * rise; }, x,
                0.0, tau, settings_);
      if (tau < dt) {
        integrate(dyn, [&setpoint](double, Vec& u) { u = setpoint; }, x, tau, dt, settings_);
      }
      end = setpoint;
      break;
    }
    case ControlHold::Lag: {
      // First-order lag: the applied control relaxes from a toward the set-point f,
      // u(t) = f + (a - f) exp(-t / tau). (The original simulate.m evaluates
      // a + (f - a) exp(-t / tau) instead, which jumps to f at the start of the interval and
      // relaxes back toward a.)
      const Vec start = applied;
      const Vec offset = start - setpoint;
      const auto lagged = [&setpoint, &offset, tau](double t, Vec& u) {
        u = setpoint + std::exp(-t / tau) * offset;
      };
      integrate(dyn, lagged, x, 0.0, dt, settings_);
      lagged(dt, end);
      break;
    }
  }

  Vec next = Eigen::Map<const Vec>(x.data(), z.size());
  if (!next.allFinite()) throw NumericalError("simulator: the state became non-finite");
  applied = end;
  return next;
}

}  // namespace pilco
