#pragma once
// Upper (and a few lower) bounds on scenario values and the command-line options that override
// them: far beyond any real task, low enough that an absurd value is refused when the file is
// read, with the field named, instead of ending later in an exhausted memory, a run of years
// or an integrator that cannot take a step. The scenario spec (and so the JSON Schema and
// `pilco list`) states each one.
namespace pilco::limits {

inline constexpr double kMaxHorizon = 10000;             ///< learning.horizon, --horizon
inline constexpr double kMaxRandomRollouts = 1000;       ///< learning.random_rollouts
inline constexpr double kMaxIterations = 10000;          ///< learning.iterations, --iterations
inline constexpr double kMaxOptimiserIterations = 1e6;   ///< optimiser.max_iterations, --max-iterations
inline constexpr double kMaxOptimiserEvaluations = 1e8;  ///< optimiser.max_evaluations
inline constexpr double kMaxMemory = 1000;               ///< optimiser.memory
inline constexpr double kMaxEvaluationsPerIteration = 10000;
inline constexpr double kMaxFreshStarts = 64;            ///< optimiser.fresh_starts
inline constexpr double kMaxBasisFunctions = 10000;      ///< policy.basis_functions
inline constexpr double kMaxInducingPoints = 10000;      ///< dynmodel.inducing_points
inline constexpr double kMaxTrainingIterations = 1e6;    ///< dynmodel.{full,sparse}_iterations
inline constexpr double kMaxRollouts = 10000;            ///< pilco evaluate --rollouts
inline constexpr double kMaxSamplingTime = 3600;         ///< plant.sampling_time, hold_time [s]
inline constexpr double kMinOdeRelativeTolerance = 1e-15;  ///< below double precision
inline constexpr double kMinOdeAbsoluteTolerance = 1e-20;

}  // namespace pilco::limits
