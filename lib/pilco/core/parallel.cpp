#include "pilco/core/parallel.hpp"

#include <sched.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "pilco/core/error.hpp"

namespace pilco {
namespace {

thread_local bool insideTask = false;  // nested loops run serially instead of deadlocking

// A sleeping thread takes tens of microseconds to wake, as long as a whole GP prediction with
// few training points; so the threads wait this long awake, checking a flag, before they sleep.
// The loops of one policy evaluation come closer together than this, and a run between them
// (Ipopt's own step, a rollout) lets the threads sleep after it.
constexpr std::chrono::microseconds kAwakeWait{200};

/// Polls `ready` for at most kAwakeWait; true once it holds.
template <class Ready>
bool waitAwake(const Ready& ready) {
  const auto until = std::chrono::steady_clock::now() + kAwakeWait;
  for (int round = 1;; ++round) {
    for (int i = 0; i < 64; ++i) {
      if (ready()) return true;
      __builtin_ia32_pause();
    }
    if (std::chrono::steady_clock::now() >= until) return ready();
    // Now and then, a thread of another process waiting for this core goes first (where runs
    // share the cores, the waiting would otherwise take their time).
    if (round % 8 == 0) sched_yield();
  }
}

class Pool {
 public:
  explicit Pool(int threads) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
      stopping_.store(true);
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  [[nodiscard]] int size() const { return static_cast<int>(workers_.size()) + 1; }

  void run(Index count, const std::function<void(Index)>& task) {
    std::unique_lock<std::mutex> runLock(runMutex_);  // one parallel loop at a time
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = &task;
      count_ = count;
      next_.store(0);
      done_.store(0);
      error_ = nullptr;
      ++generation_;
      published_.store(generation_, std::memory_order_release);
    }
    wake_.notify_all();
    work(task, count);
    waitAwake([&] { return done_.load() == count && busy_.load() == 0; });
    std::unique_lock<std::mutex> lock(mutex_);
    // Every worker that joined this loop must have left it before its counters are reset for
    // the next one: a worker that read next_ before the reset would otherwise take an index of
    // the next loop, with this loop's task or none.
    finished_.wait(lock, [&] { return done_.load() == count && busy_ == 0; });
    task_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void work(const std::function<void(Index)>& task, Index count) {
    for (;;) {
      const Index k = next_.fetch_add(1);
      if (k >= count) return;
      try {
        insideTask = true;
        task(k);
        insideTask = false;
      } catch (...) {
        insideTask = false;
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
      if (done_.fetch_add(1) + 1 == count) {
        std::lock_guard<std::mutex> lock(mutex_);
        finished_.notify_all();
      }
    }
  }

  void workerLoop() {
    std::uint64_t seen = 0;
    for (;;) {
      const std::function<void(Index)>* task = nullptr;
      Index count = 0;
      waitAwake([&] { return published_.load(std::memory_order_acquire) != seen || stopping_.load(); });
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || (generation_ != seen && task_ != nullptr); });
        if (stop_) return;
        seen = generation_;
        task = task_;
        count = count_;
        ++busy_;
      }
      work(*task, count);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        --busy_;
      }
      finished_.notify_all();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex runMutex_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(Index)>* task_ = nullptr;
  Index count_ = 0;
  std::atomic<Index> next_{0}, done_{0};
  std::exception_ptr error_;
  std::uint64_t generation_ = 0;
  std::atomic<std::uint64_t> published_{0};  // generation_, for the threads waiting awake
  std::atomic<int> busy_{0};  // workers inside the current loop; changed under mutex_
  bool stop_ = false;
  std::atomic<bool> stopping_{false};
};

std::atomic<int>& requestedThreads() {
  static std::atomic<int> requested{0};
  return requested;
}

int wholeNumberFrom(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr) return 0;
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && n >= 1 && n <= 4096 ? static_cast<int>(n) : 0;
}

int defaultThreads() {
  if (const int n = requestedThreads().load(); n >= 1) return n;
  if (const int n = wholeNumberFrom("PILCO_THREADS"); n >= 1) return n;
  // A Slurm task gets its CPUs through --cpus-per-task; the affinity mask covers the rest
  // (taskset, cgroups, other batch systems).
  if (const int n = wholeNumberFrom("SLURM_CPUS_PER_TASK"); n >= 1) return n;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n >= 1) return n;
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

Pool& pool() {
  static Pool instance(defaultThreads());
  return instance;
}

}  // namespace

int parallelThreads() { return pool().size(); }

int availableThreads() { return defaultThreads(); }

void setParallelThreads(int threads) {
  if (threads < 1) throw InvalidArgument("the thread count must be at least 1");
  requestedThreads() = threads;
}

void parallelFor(Index count, const std::function<void(Index)>& task) {
  if (count <= 0) return;
  if (count == 1 || insideTask || pool().size() == 1) {
    for (Index k = 0; k < count; ++k) task(k);
    return;
  }
  pool().run(count, task);
}

}  // namespace pilco
