#pragma once
// Runs independent tasks on the machine's cores. The calling thread takes tasks too, and tasks
// are claimed one at a time, so a busy or descheduled worker never holds the caller up for
// more than the task it is running (a plain fork/join barrier would). Results are
// deterministic as long as each task writes only its own outputs.
#include <functional>

#include "pilco/core/types.hpp"

namespace pilco {

/// Calls task(k) for k = 0 .. count-1, spread over the worker threads and the caller.
/// Exceptions thrown by tasks are rethrown in the caller (the first one).
void parallelFor(Index count, const std::function<void(Index)>& task);

/// Number of threads parallelFor uses (workers + caller): setParallelThreads's, else
/// PILCO_THREADS, else SLURM_CPUS_PER_TASK, else the CPUs the process may run on (its
/// affinity mask), else all hardware threads. Fixed at the first parallelFor.
int parallelThreads();

/// The count parallelThreads would choose, without starting the pool.
int availableThreads();

/// Sets the thread count (the --threads option); only before the first parallelFor.
void setParallelThreads(int threads);

}  // namespace pilco
