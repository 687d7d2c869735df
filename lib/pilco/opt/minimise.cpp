#include "pilco/opt/minimise.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpJournalist.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <dlfcn.h>

#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <string_view>

#include "pilco/core/error.hpp"

namespace pilco {
namespace {

// Ipopt treats bounds at or beyond +-1e19 (nlp_lower/upper_bound_inf) as absent.
constexpr double kNoBound = 2e19;

// From this many parameters the step's linear system is ordered by SCOTCH (see runIpopt).
constexpr Index kNestedDissectionParameters = 1000;

// See the header: MUMPS (and Ipopt 3.11) cannot run two solves at once. Held whenever Ipopt code
// runs, released while the objective runs.
std::mutex& ipoptMutex() {
  static std::mutex mutex;
  return mutex;
}

/// The BLAS under Ipopt (MUMPS) runs one thread. The project's own pool is its parallelism:
/// BLAS threads on these small problems only spin, and their number changes the rounding of
/// Ipopt's linear algebra, so an environment variable (OPENBLAS_NUM_THREADS, OMP_NUM_THREADS,
/// GOTO_NUM_THREADS) would change the optimisation's path. Whichever threaded BLAS or OpenMP
/// runtime the process has loaded is told so through its own entry point, looked up at run
/// time (a reference BLAS has none, and needs none).
void limitBlasThreads() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads",
                             "bli_thread_set_num_threads", "MKL_Set_Num_Threads",
                             "omp_set_num_threads"}) {
      if (void* symbol = dlsym(RTLD_DEFAULT, name)) reinterpret_cast<void (*)(int)>(symbol)(1);
    }
  });
}

OptimiserStatus optimiserStatus(Ipopt::ApplicationReturnStatus status) {
  using S = OptimiserStatus;
  switch (status) {
    case Ipopt::Solve_Succeeded: return S::SolveSucceeded;
    case Ipopt::Solved_To_Acceptable_Level: return S::SolvedToAcceptableLevel;
    case Ipopt::Infeasible_Problem_Detected: return S::InfeasibleProblemDetected;
    case Ipopt::Search_Direction_Becomes_Too_Small: return S::SearchDirectionBecomesTooSmall;
    case Ipopt::Diverging_Iterates: return S::DivergingIterates;
    case Ipopt::User_Requested_Stop: return S::UserRequestedStop;
    case Ipopt::Feasible_Point_Found: return S::FeasiblePointFound;
    case Ipopt::Maximum_Iterations_Exceeded: return S::MaximumIterationsExceeded;
    case Ipopt::Restoration_Failed: return S::RestorationFailed;
    case Ipopt::Error_In_Step_Computation: return S::ErrorInStepComputation;
    case Ipopt::Maximum_CpuTime_Exceeded: return S::MaximumCpuTimeExceeded;
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return S::NotEnoughDegreesOfFreedom;
    case Ipopt::Invalid_Problem_Definition: return S::InvalidProblemDefinition;
    case Ipopt::Invalid_Option: return S::InvalidOption;
    case Ipopt::Invalid_Number_Detected: return S::InvalidNumberDetected;
    case Ipopt::Unrecoverable_Exception: return S::UnrecoverableException;
    case Ipopt::NonIpopt_Exception_Thrown: return S::NonIpoptExceptionThrown;
    case Ipopt::Insufficient_Memory: return S::InsufficientMemory;
    case Ipopt::Internal_Error: return S::InternalError;
  }
  return S::UnknownStatus;
}

/// One evaluation of the objective: its value and, when asked for, its gradient at one point.
struct Evaluation {
  Vec x;
  Vec gradient;  ///< empty until computed
  double value = 0;
  bool ok = false;
};

/// Calls f at x, with its gradient when `withGradient`, with the Ipopt mutex released (when a
/// lock is given), so that the objectives of concurrent minimise calls run in parallel.
/// NumericalError and non-finite results mark the evaluation failed; any other exception is
/// left to the caller.
Evaluation evaluate(const ObjectiveFunction& f, const Vec& x,
                    std::unique_lock<std::mutex>* lock, bool withGradient = true) {
  Evaluation e;
  e.x = x;
  if (withGradient) e.gradient = Vec::Zero(x.size());
  struct Unlocked {
    std::unique_lock<std::mutex>* lock;
    explicit Unlocked(std::unique_lock<std::mutex>* l) : lock(l) {
      if (lock) lock->unlock();
    }
    ~Unlocked() {
      if (lock) lock->lock();
    }
    Unlocked(const Unlocked&) = delete;
    Unlocked& operator=(const Unlocked&) = delete;
  };
  try {
    const Unlocked unlocked(lock);
    e.value = f(e.x, withGradient ? &e.gradient : nullptr);
  } catch (const NumericalError&) {
    e.ok = false;
    return e;
  }
  if (withGradient && e.gradient.size() != x.size())
    throw InvalidArgument("minimise: the objective changed the size of the gradient to " +
                          std::to_string(e.gradient.size()) + " (expected " +
                          std::to_string(x.size()) + ")");
  e.ok = std::isfinite(e.value) && e.gradient.allFinite();
  return e;
}

/// The NLP seen by Ipopt: min f(x), lower <= x <= upper, no constraints.
class ObjectiveNlp final : public Ipopt::TNLP {
 public:
  /// `start` has its gradient. The offsets: the iterations and evaluations of earlier runs of
  /// the same minimisation, added to what the progress callback sees.
  ObjectiveNlp(const ObjectiveFunction& f, Evaluation start, const MinimiseSettings& settings,
               std::unique_lock<std::mutex>& lock, Index iterationOffset = 0, Index evaluationOffset = 0)
      : f_(f), settings_(settings), lower_(settings.lower), upper_(settings.upper), lock_(lock),
        last_(std::move(start)), iterationOffset_(iterationOffset), evaluationOffset_(evaluationOffset) {
    best_ = last_;
    bestWithGradient_ = last_;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJacobian,
                    Ipopt::Index& nnzHessian, IndexStyleEnum& indexStyle) override {
    n = static_cast<Ipopt::Index>(best_.x.size());
    m = 0;
    nnzJacobian = 0;
    nnzHessian = 0;  // limited-memory Hessian: Ipopt never asks for eval_h
    indexStyle = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xLower, Ipopt::Number* xUpper,
                       Ipopt::Index /*m*/, Ipopt::Number* /*gLower*/,
                       Ipopt::Number* /*gUpper*/) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xLower[i] = lower_.size() > 0 ? std::max(lower_(i), -kNoBound) : -kNoBound;
      xUpper[i] = upper_.size() > 0 ? std::min(upper_(i), kNoBound) : kNoBound;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ,
                          Ipopt::Number* /*zL*/, Ipopt::Number* /*zU*/, Ipopt::Index /*m*/,
                          bool initLambda, Ipopt::Number* /*lambda*/) override {
    if (!initX || initZ || initLambda) return false;  // no warm start: only x is provided
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = best_.x(i);
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool /*newX*/,
              Ipopt::Number& value) override {
    if (!at(n, x, !settings_.lazyGradient)) return false;
    value = last_.value;
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool /*newX*/,
                   Ipopt::Number* gradient) override {
    if (!at(n, x, true)) return false;
    for (Ipopt::Index i = 0; i < n; ++i) gradient[i] = last_.gradient(i);
    return true;
  }

  bool eval_g(Ipopt::Index /*n*/, const Ipopt::Number* /*x*/, bool /*newX*/, Ipopt::Index /*m*/,
              Ipopt::Number* /*g*/) override {
    return true;
  }

  bool eval_jac_g(Ipopt::Index /*n*/, const Ipopt::Number* /*x*/, bool /*newX*/,
                  Ipopt::Index /*m*/, Ipopt::Index /*nnz*/, Ipopt::Index* /*rows*/,
                  Ipopt::Index* /*cols*/, Ipopt::Number* /*values*/) override {
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode /*mode*/, Ipopt::Index iteration,
                             Ipopt::Number objective, Ipopt::Number /*infPr*/,
                             Ipopt::Number /*infDu*/, Ipopt::Number /*mu*/,
                             Ipopt::Number /*dNorm*/, Ipopt::Number /*regularisation*/,
                             Ipopt::Number /*alphaDu*/, Ipopt::Number /*alphaPr*/,
                             Ipopt::Index /*lsTrials*/, const Ipopt::IpoptData* /*data*/,
                             Ipopt::IpoptCalculatedQuantities* /*quantities*/) override {
    iterations_ = iteration;
    evaluationsAtIteration_ = evaluations_;
    iterating_ = true;
    // The accepted trial point is the last one evaluated (the start at iteration 0).
    if (last_.ok) iterate_ = last_.x;
    anchored_ = false;
    probed_ = false;
    if (error_ || exhausted_ || lineSearchStalled_) return false;  // false stops Ipopt (User_Requested_Stop)
    // A later run's iteration 0 is the earlier run's last iterate, already reported.
    if (settings_.progress && (iteration > 0 || iterationOffset_ == 0)) {
      const MinimiseProgress progress{iterationOffset_ + iteration, evaluationOffset_ + evaluations_, objective,
                                      best_.value};
      bool goOn = true;
      try {
        goOn = settings_.progress(progress);
      } catch (...) {
        error_ = std::current_exception();
        return false;
      }
      if (!goOn) {
        stoppedByCaller_ = true;
        return false;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn /*status*/, Ipopt::Index /*n*/,
                         const Ipopt::Number* /*x*/, const Ipopt::Number* /*zL*/,
                         const Ipopt::Number* /*zU*/, Ipopt::Index /*m*/,
                         const Ipopt::Number* /*g*/, const Ipopt::Number* /*lambda*/,
                         Ipopt::Number /*objective*/, const Ipopt::IpoptData* /*data*/,
                         Ipopt::IpoptCalculatedQuantities* /*quantities*/) override {
    // The result is the best evaluated point, tracked in at(), not Ipopt's final iterate.
  }

  const Evaluation& best() const { return best_; }
  /// The lowest point whose gradient was computed and finite.
  const Evaluation& bestWithGradient() const { return bestWithGradient_; }
  /// With lazyGradient: the gradient failed at a point Ipopt had accepted on its value alone,
  /// which ended this run (Ipopt cannot cut back a point it has accepted).
  bool gradientFailed() const { return gradientFailed_; }
  Index evaluations() const { return evaluations_; }
  Index gradientEvaluations() const { return gradientEvaluations_; }
  Index failedEvaluations() const { return failed_; }
  Index limitedSteps() const { return limitedSteps_; }
  Index predictedRejections() const { return predictedRejections_; }
  Index iterations() const { return iterations_; }
  bool exhausted() const { return exhausted_; }
  bool lineSearchStalled() const { return lineSearchStalled_; }
  bool stoppedByCaller() const { return stoppedByCaller_; }
  const std::exception_ptr& error() const { return error_; }

 private:
  /// Makes last_ the evaluation at x (from the cache when x is the last point), with the
  /// gradient when `withGradient`, and says whether it succeeded. Exceptions never cross Ipopt:
  /// a non-numerical one is kept for minimise to rethrow, and every later request fails at once
  /// so that Ipopt stops.
  bool at(Ipopt::Index n, const Ipopt::Number* x, bool withGradient) {
    const Eigen::Map<const Vec> point(x, n);
    if (point == last_.x) return last_.ok && (!withGradient || addGradient());
    if (error_ || exhausted_ || lineSearchStalled_) return false;
    if (settings_.maxEvaluations > 0 && evaluations_ >= settings_.maxEvaluations) {
      exhausted_ = true;  // the iteration callback then stops Ipopt
      return false;
    }
    // (Not before the first iteration: the derivative checker's points come first.)
    if (settings_.maxEvaluationsPerIteration > 0 && iterating_ &&
        evaluations_ - evaluationsAtIteration_ >= settings_.maxEvaluationsPerIteration) {
      lineSearchStalled_ = true;  // likewise: every further trial point fails at once
      return false;
    }
    if (settings_.maxStep > 0 && iterating_ &&
        (point - iterate_).lpNorm<Eigen::Infinity>() > settings_.maxStep) {
      ++limitedSteps_;
      return false;  // not evaluated: Ipopt cuts the step back, as after a failed evaluation
    }
    if (iterating_ && !anchored_ && last_.ok && last_.x == iterate_ &&
        last_.gradient.size() == last_.x.size()) {
      anchor_ = last_;  // Ipopt took the iterate's gradient for its direction: the first trial
      anchored_ = true;
    }
    if (predictedRejection(point)) {
      ++predictedRejections_;
      return false;  // not evaluated, as beyond maxStep
    }
    try {
      last_ = evaluate(f_, point, &lock_, withGradient);
    } catch (...) {
      error_ = std::current_exception();
      last_.ok = false;
      return false;
    }
    ++evaluations_;
    if (withGradient) ++gradientEvaluations_;
    if (!last_.ok) {
      ++failed_;
      return false;
    }
    if (iterating_ && anchored_) {
      probe_ = last_.x;
      probeValue_ = last_.value;
      probed_ = true;
    }
    if (last_.value < best_.value) best_ = last_;
    if (withGradient && last_.value < bestWithGradient_.value) bestWithGradient_ = last_;
    return true;
  }

  /// Whether `point`, a trial point of the current line search, lies beyond the second root of
  /// the quadratic q(t) = f0 + g t + c t^2 along the step to the last rejected trial point
  /// (t = 1 there, t = 0 at the iterate): f0 and g from the iterate's value and gradient, c
  /// from the rejected point's value. Ipopt's backtracking only shortens the step along the
  /// same direction, so the point is t times that step with 0 < t < 1.
  bool predictedRejection(const Eigen::Map<const Vec>& point) const {
    if (!settings_.skipPredictedRejections || !anchored_ || !probed_ || lower_.size() > 0 ||
        upper_.size() > 0)
      return false;
    const Vec rejected = probe_ - iterate_;
    const Vec trial = point - iterate_;
    const double rr = rejected.squaredNorm();
    if (!(rr > 0.0)) return false;
    const double t = trial.dot(rejected) / rr;
    if (!(t > 0.0 && t < 1.0)) return false;
    if ((trial - t * rejected).norm() > 1e-8 * trial.norm()) return false;  // another direction
    const double slope = anchor_.gradient.dot(rejected);
    const double curvature = probeValue_ - anchor_.value - slope;
    if (!(slope < 0.0) || !(curvature > 0.0)) return false;
    return t >= -slope / curvature;
  }

  /// The gradient at last_ (evaluated without it), by a second call of f. Its value is not
  /// used: Ipopt has already compared the first. A failure fails the point.
  bool addGradient() {
    if (last_.gradient.size() == last_.x.size()) return true;
    if (error_) return false;
    Evaluation e;
    try {
      e = evaluate(f_, last_.x, &lock_, true);
    } catch (...) {
      error_ = std::current_exception();
      last_.ok = false;
      return false;
    }
    ++gradientEvaluations_;
    if (!e.ok) {
      ++failed_;
      last_.ok = false;
      gradientFailed_ = true;
      return false;
    }
    last_.gradient = std::move(e.gradient);
    if (last_.value < bestWithGradient_.value) bestWithGradient_ = last_;
    return true;
  }

  const ObjectiveFunction& f_;
  const MinimiseSettings& settings_;
  const Vec& lower_;
  const Vec& upper_;
  std::unique_lock<std::mutex>& lock_;
  Evaluation last_;  // the cache: value and gradient at the last point asked for
  Evaluation best_;  // lowest finite value so far
  Evaluation bestWithGradient_;
  Index iterationOffset_ = 0, evaluationOffset_ = 0;
  bool gradientFailed_ = false;
  Vec iterate_;      // Ipopt's current iterate, from which maxStep is measured
  Index limitedSteps_ = 0;
  // The line search's quadratic (skipPredictedRejections): the iterate's value and gradient,
  // and the last trial point evaluated in this iteration.
  Evaluation anchor_;
  bool anchored_ = false;
  Vec probe_;
  double probeValue_ = 0;
  bool probed_ = false;
  Index predictedRejections_ = 0;
  Index evaluations_ = 1;  // the start point, evaluated before Ipopt runs
  Index gradientEvaluations_ = 1;
  Index failed_ = 0;
  Index iterations_ = 0;
  bool exhausted_ = false;
  bool lineSearchStalled_ = false;
  Index evaluationsAtIteration_ = 1;  // evaluations_ when the current iteration began
  bool iterating_ = false;            // the first iteration callback has come
  bool stoppedByCaller_ = false;
  std::exception_ptr error_;
};

void validate(const Vec& x0, const MinimiseSettings& s) {
  constexpr auto kMaxInt = static_cast<Index>(std::numeric_limits<int>::max());
  if (x0.size() == 0) throw InvalidArgument("minimise: x0 is empty");
  if (x0.size() > kMaxInt) throw InvalidArgument("minimise: x0 is too large for Ipopt");
  if (!x0.allFinite()) throw InvalidArgument("minimise: x0 is not finite");
  if (s.maxIterations < 0 || s.maxIterations > kMaxInt)
    throw InvalidArgument("minimise: maxIterations must be >= 0 (got " +
                          std::to_string(s.maxIterations) + ")");
  if (!(s.acceptableTolerance >= 0) || !std::isfinite(s.acceptableTolerance) || s.acceptableIterations < 0 ||
      !(s.objectiveChangeTolerance > 0))
    throw InvalidArgument("minimise: acceptableTolerance must be >= 0 and finite, acceptableIterations >= 0, "
                          "objectiveChangeTolerance > 0");
  if (!(s.tolerance > 0) || !std::isfinite(s.tolerance))
    throw InvalidArgument("minimise: tolerance must be positive and finite (got " +
                          std::to_string(s.tolerance) + ")");
  if (!(s.maxStep >= 0) || !std::isfinite(s.maxStep))
    throw InvalidArgument("minimise: maxStep must be >= 0 and finite (got " +
                          std::to_string(s.maxStep) + ")");
  if (s.memory < 1 || s.memory > kMaxInt)
    throw InvalidArgument("minimise: memory must be >= 1 (got " + std::to_string(s.memory) + ")");
  if (!(s.maxCpuSeconds >= 0) || !std::isfinite(s.maxCpuSeconds))
    throw InvalidArgument("minimise: maxCpuSeconds must be >= 0 and finite (got " +
                          std::to_string(s.maxCpuSeconds) + ")");
  if (s.maxEvaluations < 0)
    throw InvalidArgument("minimise: maxEvaluations must be >= 0 (got " +
                          std::to_string(s.maxEvaluations) + ")");
  if (s.maxEvaluationsPerIteration < 0)
    throw InvalidArgument("minimise: maxEvaluationsPerIteration must be >= 0 (got " +
                          std::to_string(s.maxEvaluationsPerIteration) + ")");
  if (s.logLevel < 0 || s.logLevel > 12)
    throw InvalidArgument("minimise: logLevel must be in 0..12 (got " +
                          std::to_string(s.logLevel) + ")");
  const auto checkBound = [&](const Vec& bound, std::string_view name) {
    if (bound.size() != 0 && bound.size() != x0.size())
      throw InvalidArgument("minimise: " + std::string(name) + " has size " +
                            std::to_string(bound.size()) + ", x0 has size " +
                            std::to_string(x0.size()));
    if (bound.array().isNaN().any())
      throw InvalidArgument("minimise: " + std::string(name) + " contains NaN");
  };
  checkBound(s.lower, "lower");
  checkBound(s.upper, "upper");
  for (Index i = 0; i < x0.size(); ++i) {
    const double lo = s.lower.size() > 0 ? s.lower(i) : -std::numeric_limits<double>::infinity();
    const double hi = s.upper.size() > 0 ? s.upper(i) : std::numeric_limits<double>::infinity();
    const auto fail = [&](std::string_view what) {
      std::ostringstream message;
      message << "minimise: component " << i << ": " << what << " (x0 = " << x0(i)
              << ", bounds [" << lo << ", " << hi << "])";
      throw InvalidArgument(message.str());
    };
    if (lo > hi) fail("lower > upper");
    if (lo == std::numeric_limits<double>::infinity()) fail("lower is +inf");
    if (hi == -std::numeric_limits<double>::infinity()) fail("upper is -inf");
    if (x0(i) < lo || x0(i) > hi) fail("x0 lies outside its bounds");
  }
}

// Option setters that refuse to let a rejected option pass silently.
void setOption(Ipopt::OptionsList& options, const std::string& name, const std::string& value) {
  if (!options.SetStringValue(name, value))
    throw InvalidArgument("minimise: Ipopt rejected option " + name + " = " + value);
}
void setOption(Ipopt::OptionsList& options, const std::string& name, Index value) {
  if (!options.SetIntegerValue(name, static_cast<Ipopt::Index>(value)))
    throw InvalidArgument("minimise: Ipopt rejected option " + name + " = " +
                          std::to_string(value));
}
void setOption(Ipopt::OptionsList& options, const std::string& name, double value) {
  if (!options.SetNumericValue(name, value))
    throw InvalidArgument("minimise: Ipopt rejected option " + name + " = " +
                          std::to_string(value));
}

}  // namespace

bool StallRule::stalled(double bestValue) {
  best_.push_back(bestValue);
  const auto k = static_cast<std::size_t>(window_);
  if (k == 0 || best_.size() <= k) return false;
  const double before = best_[best_.size() - 1 - k];
  return before - bestValue <= tolerance_ * std::abs(bestValue);
}

namespace {

/// One run of Ipopt from `start` (evaluated, with its gradient), under the Ipopt mutex `lock`.
struct IpoptRun {
  Ipopt::SmartPtr<ObjectiveNlp> nlp;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  Index iterations = 0;
};

IpoptRun runIpopt(const ObjectiveFunction& f, Evaluation start, const MinimiseSettings& settings,
                  Index iterationOffset, Index evaluationOffset, std::unique_lock<std::mutex>& lock) {
  // No console journal: Ipopt never writes to stdout, whatever its print level.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  if (settings.log != nullptr) {
    Ipopt::SmartPtr<Ipopt::StreamJournal> journal =
        new Ipopt::StreamJournal("pilco_log", static_cast<Ipopt::EJournalLevel>(settings.logLevel));
    journal->SetOutputStream(settings.log);
    journal->SetAllPrintLevels(static_cast<Ipopt::EJournalLevel>(settings.logLevel));
    journal->SetPrintLevel(Ipopt::J_DBG, Ipopt::J_NONE);
    app->Jnlst()->AddJournal(Ipopt::GetRawPtr(journal));
  }

  Ipopt::OptionsList& options = *app->Options();
  setOption(options, "print_level", Index{0});
  setOption(options, "sb", std::string("yes"));
  setOption(options, "hessian_approximation", std::string("limited-memory"));
  setOption(options, "limited_memory_max_history", settings.memory);
  // The quasi-Newton matrix enters the step's linear system as extra rows and columns, solved
  // in one factorisation, instead of by Sherman-Morrison with two solves per stored pair:
  // MUMPS's fixed cost per solve dominated Ipopt's own time (with 100 pairs, 1.4 evaluations'
  // worth per iteration at cart-pole sizes with 40 training points; 0.5 this way).
  setOption(options, "limited_memory_aug_solver", std::string("extended"));
  // MUMPS reserves its estimated workspace plus this percentage and clears all of it at every
  // factorisation. Ipopt's default of 1000 made that clearing (and the page faults of getting the
  // memory) half of Ipopt's time per iteration with 1408 parameters and 100 pairs; the factors
  // are the same, and Ipopt enlarges the workspace and refactorises if MUMPS runs short.
  setOption(options, "mumps_mem_percent", Index{20});
  // With many parameters MUMPS's automatic fill-reducing ordering turns the quasi-Newton
  // matrix's dense rows into one dense front of all parameters (a factorisation of cubic cost,
  // 40 ms per iteration with 1408 parameters and 100 pairs). SCOTCH's nested dissection keeps
  // the fronts small: 2.3 times faster there, 3.3 times with 1810, about even near 800 and slower
  // below (pilco_bench --call optimiser), so it is used from kNestedDissectionParameters on.
  if (start.x.size() >= kNestedDissectionParameters) setOption(options, "mumps_pivot_order", Index{3});
  setOption(options, "limited_memory_initialization",
            std::string(settings.initialScaling == QuasiNewtonScaling::GradientCurvature ? "scalar2" : "scalar1"));
  setOption(options, "max_iter", settings.maxIterations);
  setOption(options, "tol", settings.tolerance);
  setOption(options, "acceptable_tol",
            settings.acceptableTolerance > 0 ? settings.acceptableTolerance : settings.tolerance);
  setOption(options, "acceptable_iter", settings.acceptableIterations);
  setOption(options, "acceptable_obj_change_tol", settings.objectiveChangeTolerance);
  setOption(options, "mu_strategy", std::string("adaptive"));
  setOption(options, "bound_relax_factor", 0.0);
  if (settings.maxCpuSeconds > 0) setOption(options, "max_cpu_time", settings.maxCpuSeconds);
  if (settings.derivativeTest) {
    setOption(options, "derivative_test", std::string("first-order"));
    // Check at x0 itself, not at a random point near it.
    setOption(options, "point_perturbation_radius", 0.0);
  }
  // An empty file name: no ipopt.opt from the working directory can change the options.
  if (app->Initialize(std::string()) != Ipopt::Solve_Succeeded)
    throw InvalidArgument("minimise: Ipopt rejected its options");

  IpoptRun run;
  run.nlp = new ObjectiveNlp(f, std::move(start), settings, lock, iterationOffset, evaluationOffset);
  run.status = app->OptimizeTNLP(Ipopt::GetRawPtr(run.nlp));
  if (run.nlp->error()) std::rethrow_exception(run.nlp->error());
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics();
  run.iterations = Ipopt::IsValid(statistics) ? statistics->IterationCount() : run.nlp->iterations();
  return run;
}

}  // namespace

MinimiseResult minimise(const ObjectiveFunction& f, const Vec& x0,
                        const MinimiseSettings& settings) {
  validate(x0, settings);
  if (!f) throw InvalidArgument("minimise: the objective is empty");
  limitBlasThreads();

  // The start point, outside Ipopt: its failure is the caller's problem, not a step to cut back.
  Evaluation start = evaluate(f, x0, nullptr);
  if (!start.ok) throw NumericalError("minimise: the objective is not finite at the start point");

  // Declared before everything Ipopt owns, so that those are destroyed with the lock still held.
  std::unique_lock<std::mutex> lock(ipoptMutex());

  MinimiseResult result;
  result.initialValue = start.value;
  IpoptRun run = runIpopt(f, std::move(start), settings, 0, 0, lock);
  const auto add = [&](const IpoptRun& r, Index reusedStart) {
    const ObjectiveNlp& nlp = *r.nlp;
    if (result.x.size() == 0 || nlp.best().value < result.value) {
      result.x = nlp.best().x;
      result.value = nlp.best().value;
    }
    // A later run starts from an evaluated point: it is not counted twice.
    result.evaluations += nlp.evaluations() - reusedStart;
    result.gradientEvaluations += nlp.gradientEvaluations() - reusedStart;
    result.failedEvaluations += nlp.failedEvaluations();
    result.limitedSteps += nlp.limitedSteps();
    result.predictedRejections += nlp.predictedRejections();
    result.iterations += r.iterations;
  };
  add(run, 0);
  // A lazy run ends when the gradient fails at a point Ipopt accepted on its value: the search
  // goes on, with the gradient at every point (where such a point is cut back), from the lowest
  // point whose gradient is known, for the iterations and evaluations left.
  const Ipopt::SmartPtr<ObjectiveNlp> firstNlp = run.nlp;  // kept alive past a second run
  const ObjectiveNlp& first = *firstNlp;
  const Index iterationsLeft = settings.maxIterations - result.iterations;
  const Index evaluationsLeft = settings.maxEvaluations > 0 ? settings.maxEvaluations - result.evaluations : 1;
  MinimiseSettings eager = settings;  // outlives the run that refers to it
  if (settings.lazyGradient && first.gradientFailed() && run.status == Ipopt::Invalid_Number_Detected &&
      !first.stoppedByCaller() && !first.exhausted() &&
      !first.lineSearchStalled() && iterationsLeft > 0 && evaluationsLeft > 0) {
    eager.lazyGradient = false;
    eager.derivativeTest = false;
    eager.maxIterations = iterationsLeft;
    if (settings.maxEvaluations > 0) eager.maxEvaluations = evaluationsLeft + 1;  // + the start
    Evaluation restart = first.bestWithGradient();
    run = runIpopt(f, std::move(restart), eager, result.iterations, result.evaluations - 1, lock);
    add(run, 1);
  }
  const ObjectiveNlp& last = *run.nlp;
  result.status = last.exhausted()           ? OptimiserStatus::MaximumEvaluationsExceeded
                  : last.lineSearchStalled() ? OptimiserStatus::LineSearchStalled
                  : last.stoppedByCaller() ? OptimiserStatus::StoppedByCaller
                                           : optimiserStatus(run.status);
  result.converged = converged(optimiserStatus(run.status));
  return result;
}

}  // namespace pilco
