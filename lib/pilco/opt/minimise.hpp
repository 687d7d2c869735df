#pragma once
// Smooth minimisation of f: R^n -> R from a value and gradient, with optional box bounds: a thin,
// strict adapter over Ipopt (interior point method, limited-memory BFGS Hessian approximation).
//
//   minimise f(x)  subject to  lower <= x <= upper   (no other constraints)
//
// Ipopt options used (anything Ipopt rejects is an InvalidArgument, never ignored):
//   hessian_approximation      limited-memory (only f and its gradient are needed)
//   limited_memory_max_history settings.memory
//   limited_memory_initialization  settings.initialScaling: scalar1 or scalar2
//   limited_memory_aug_solver  extended (the quasi-Newton pairs as rows of one linear system)
//   mumps_mem_percent          20 (the workspace MUMPS reserves beyond its estimate; Ipopt's
//                              default is 1000, and MUMPS clears all of it at every factorisation)
//   max_iter, tol              settings.maxIterations, settings.tolerance; acceptable_tol is set to
//                              the same tolerance, so "Solved_To_Acceptable_Level" means the same
//                              bar was met by Ipopt's acceptable-point heuristic
//   max_cpu_time               settings.maxCpuSeconds when > 0
//   bound_relax_factor         0: the objective is only ever evaluated inside the box
//   mu_strategy                adaptive
//   derivative_test            first-order when settings.derivativeTest, at x0 itself
//                              (point_perturbation_radius 0); its finite-difference points count
//                              as evaluations and take part in the best-point tracking
//   print_level 0, sb yes      and no console journal at all: nothing is ever printed on stdout;
//                              Ipopt's output goes only to settings.log when that is set
// No options file (ipopt.opt) is read.
//
// Evaluation contract:
//  * f is called once per distinct point (value and gradient together; Ipopt asks for the value
//    and the gradient at the same x separately, the second request is served from a cache).
//  * A point where f throws pilco::NumericalError, or returns a non-finite value or gradient, is a
//    failed evaluation: Ipopt is told the evaluation failed and cuts its step back. Such points
//    are counted in MinimiseResult::failedEvaluations and never become the result.
//  * Any other exception from f (or a gradient of the wrong size, reported as InvalidArgument)
//    stops the optimisation at once and is rethrown from minimise.
//
// Thread safety: minimise may be called from several threads at once (with different objectives).
// Each call has its own Ipopt application and state. However, the linear solver of Debian's
// Ipopt 3.11, MUMPS 5 (sequential), keeps state in global Fortran module variables during a
// factorisation, and two concurrent solves crash in its load-balancing setup
// ("PB allocation in DMUMPS_LOAD_INIT"). Ipopt itself also keeps a few unguarded statics in 3.11.
// So all Ipopt code of all minimise calls in the process is serialised by one mutex, which is
// released while the objective runs: the objectives of concurrent calls (the expensive part, e.g.
// GP marginal likelihoods) still run in parallel; only Ipopt's own bookkeeping and its small
// linear algebra take turns. Code outside this function that calls Ipopt or MUMPS directly in
// another thread is not covered by that mutex.
#include <functional>
#include <vector>
#include <iosfwd>
#include <string>

#include "pilco/core/types.hpp"
#include "pilco/opt/optimiser_status.hpp"

namespace pilco {

/// f(x) and, when `gradient` is non-null, its gradient into *gradient (already sized like x; it
/// must keep that size). May throw pilco::NumericalError for x where f is not defined
/// numerically (e.g. a kernel matrix that cannot be factorised): the optimiser then treats the
/// point as failed (Ipopt backtracks) instead of crashing.
using ObjectiveFunction = std::function<double(const Vec& x, Vec* gradient)>;

/// What the progress callback sees after each iteration.
struct MinimiseProgress {
  Index iteration = 0;    ///< Ipopt's iteration counter (0: the start)
  Index evaluations = 0;  ///< calls of f so far, the start point included
  double value = 0;       ///< f at Ipopt's current iterate
  double bestValue = 0;   ///< lowest f evaluated so far
};

/// A stopping rule on the best value: fed after every iteration, it says "stalled" once the
/// best value improved by less than `tolerance` of its size over the last `window` iterations
/// (window 0: never).
class StallRule {
 public:
  StallRule(Index window, double tolerance) : window_(window), tolerance_(tolerance) {}
  /// Records the best value after one more iteration; true when the search has stalled.
  bool stalled(double bestValue);

 private:
  Index window_;
  double tolerance_;
  std::vector<double> best_;
};

/// The scalar sigma of the quasi-Newton matrix's start sigma I, from the last step s and
/// gradient change y (Ipopt's limited_memory_initialization).
enum class QuasiNewtonScaling {
  StepCurvature,      ///< sigma = s'y / s's (Ipopt's scalar1, its default)
  GradientCurvature,  ///< sigma = y'y / s'y (scalar2, the usual L-BFGS choice: unit steps are
                      ///< accepted far more often, fewer evaluations per iteration)
};

struct MinimiseSettings {
  Index maxIterations = 100;  ///< Ipopt max_iter (>= 0; 0 evaluates the start only)
  double tolerance = 1e-6;    ///< Ipopt tol (> 0): on the scaled KKT error, i.e. essentially the
                              ///< largest gradient component (projected at active bounds)
  Index memory = 10;          ///< limited_memory_max_history (>= 1)
  QuasiNewtonScaling initialScaling = QuasiNewtonScaling::StepCurvature;
  /// Largest component of any step from the current iterate (0: no limit). Ipopt's line search
  /// only backtracks from the quasi-Newton step, which along a direction of little curvature
  /// can be thousands of units long (an RBF policy's log length-scales jumping from 1 to 3000,
  /// i.e. to a constant policy, in one step). A trial point farther than this is refused
  /// without being evaluated, so Ipopt halves the step until it lies within the limit.
  double maxStep = 0;
  /// Ipopt's "acceptable" stop: after `acceptableIterations` consecutive iterations with the
  /// KKT error below acceptableTolerance (0: the tolerance itself) and the relative change of
  /// the objective below objectiveChangeTolerance. Objectives whose rounding noise keeps the
  /// gradient above `tolerance` (e.g. a GP evidence of size 1e3) stop here instead of
  /// spending their remaining iterations in failing line searches.
  double acceptableTolerance = 0;
  Index acceptableIterations = 15;
  double objectiveChangeTolerance = 1e20;
  /// Optional bounds (both empty: unbounded). Either may be empty while the other is not; a
  /// non-empty one has the size of x0. Entries may be -inf / +inf (no bound for that
  /// component); lower(i) == upper(i) fixes x(i). x0 must lie within the bounds: a start
  /// outside them is an InvalidArgument (it is not projected), since it usually means the
  /// caller's parameters and bounds disagree.
  Vec lower, upper;
  /// Ipopt max_cpu_time in seconds (0: no limit). Ipopt 3.11 measures the CPU time of the whole
  /// process (all threads), so with concurrent work the limit is reached sooner.
  double maxCpuSeconds = 0;
  /// Runs Ipopt's first-order derivative checker at the start point; its report goes to `log`
  /// (set one, or the report is lost). For checking a user's gradient.
  bool derivativeTest = false;
  /// Ipopt's own output (iteration table, derivative checker report) when non-null; it must
  /// outlive the call. Written to only while this call holds the Ipopt mutex.
  std::ostream* log = nullptr;
  int logLevel = 5;  ///< Ipopt print level for `log` (0..12; 5 is Ipopt's usual table)
  /// Limit on the calls of f, the start point included (0: none). Once reached, no further
  /// point is evaluated and the optimisation stops with status "Maximum_Evaluations_Exceeded".
  Index maxEvaluations = 0;
  /// Limit on the calls of f within one iteration, i.e. the trial points of one line search
  /// (0: none). A line search that needs more has reached the objective's rounding noise (the
  /// step has been halved that many times): no further point is evaluated and the optimisation
  /// stops with status "Line_Search_Stalled".
  Index maxEvaluationsPerIteration = 0;
  /// Called after every Ipopt iteration (from the thread that called minimise, while it holds
  /// the Ipopt mutex: keep it short). Returning false stops the optimisation with status
  /// "Stopped_By_Caller"; the best point so far is the result, as always.
  std::function<bool(const MinimiseProgress&)> progress;
  /// Trial points of the line search are evaluated without the gradient; it is computed (by a
  /// second call of f, with the gradient) only where Ipopt asks for it, at the accepted
  /// points. Pays off when f alone costs well under f with its gradient and line searches
  /// often backtrack (a policy's J: about 0.4 of the cost, 2-4 trial points per iteration);
  /// for objectives whose gradient comes almost free with the value, it doubles the work.
  /// Ipopt cannot cut back a point it has accepted: where the gradient fails at one whose value
  /// was finite, the search goes on from the lowest point with a gradient, computing the
  /// gradient at every point from there, for the iterations and evaluations left.
  bool lazyGradient = false;
  /// Trial points of a backtracking line search that are predicted to raise f are refused
  /// without being evaluated, as beyond maxStep: Ipopt halves the step and asks again. The
  /// prediction is the quadratic along the search direction through f and its slope at the
  /// iterate and f at the last trial point rejected in this line search; a point beyond the
  /// quadratic's second root (where it climbs back to f at the iterate) is refused. Ipopt
  /// would reject such a point anyway unless f there is lower than the quadratic says, so an
  /// overshooting quasi-Newton step costs one evaluation of f instead of one per halving.
  /// Applies only without bounds (with bounds Ipopt's line search tests a barrier function).
  bool skipPredictedRejections = false;
};

struct MinimiseResult {
  /// The best point evaluated (lowest finite f over all successful evaluations, the start point
  /// included), not necessarily Ipopt's last iterate. Whatever Ipopt's status, this is the
  /// answer to use: result.value <= result.initialValue always. Near a minimum, differences of
  /// f fall to rounding level (about eps |f|), so when f* is far from zero the lowest computed
  /// value may belong to a point a little farther from the minimiser than Ipopt's last iterate:
  /// by about sqrt(eps |f*| / curvature) in x, with the same value up to rounding.
  Vec x;
  double value = 0;         ///< f(x)
  double initialValue = 0;  ///< f(x0)
  Index iterations = 0;     ///< Ipopt iterations
  Index evaluations = 0;    ///< calls of f (distinct points), the start point included
  Index gradientEvaluations = 0;  ///< of the calls of f, those with the gradient (the start
                                  ///< included; with lazyGradient, a point's second call)
  Index failedEvaluations = 0;  ///< of which failed (NumericalError or non-finite result)
  Index limitedSteps = 0;  ///< trial points refused unevaluated for lying beyond maxStep
  Index predictedRejections = 0;  ///< trial points refused unevaluated by skipPredictedRejections
  /// Ipopt's return status (SolveSucceeded, MaximumIterationsExceeded, RestorationFailed, ...)
  /// or the optimiser's own MaximumEvaluationsExceeded, LineSearchStalled and StoppedByCaller.
  OptimiserStatus status = OptimiserStatus::UnknownStatus;
  bool converged = false;  ///< status is Solve_Succeeded or Solved_To_Acceptable_Level
};

/// Minimises f from x0. Throws InvalidArgument for an empty or non-finite x0, bounds of the
/// wrong size, NaN bounds, lower > upper, lower = +inf or upper = -inf, x0 outside the bounds,
/// or settings out of range; NumericalError("minimise: the objective is not finite at the start
/// point") when f(x0) throws NumericalError or is not finite (value or gradient); and rethrows
/// any other exception of f.
MinimiseResult minimise(const ObjectiveFunction& f, const Vec& x0,
                        const MinimiseSettings& settings = {});

}  // namespace pilco
