#pragma once
// Shared by the libFuzzer harnesses of the file readers (tests/fuzz/fuzz_*.cpp).
//
// The readers' documented failure modes are exceptions: pilco::InvalidArgument (and its
// spec::InputError), pilco::IoError, pilco::NumericalError, all pilco::Error. They are the
// expected outcome for most inputs and are caught here. Other std::exception types are caught
// as well (the harness is about memory errors, undefined behaviour, hangs and std::terminate),
// but each type is reported once on stderr, since a reader's contract names only pilco::Error;
// with PILCO_FUZZ_STRICT=1 they abort instead (a finding). Exceptions not derived from
// std::exception escape and end in std::terminate: a finding.
//
// PILCO_FUZZ_ROUNDTRIP=1 adds the writers' round trip to the model, policy and trajectory
// harnesses (what the reader accepts, the writer writes and the reader reads back bit for bit)
// and the `pilco check` one to the scenario harness (the effective scenario reads back to
// the same effective scenario); a difference aborts. Off by default.
//
// PILCO_FUZZ_SCENARIO overrides the scenario (default: configs/cartpole.yaml, at build time)
// that the model, policy and trajectory files are checked against.
//
// Two things keep a run going for its whole time:
// * The known hang of yaml-cpp 0.7 (Debian's libyaml-cpp0.7): YAML::LoadAll on a stream that
//   starts with a stray ',' (e.g. the one-byte file ",") loops for ever, appending null
//   documents until memory runs out (jbeder/yaml-cpp#1040, fixed upstream by #1318/#1319).
//   The readers went through LoadAll until commit b4249cd (now YAML::Load, and a value starting
//   with ',' is refused first); on a tree before it the fuzzer finds this within seconds, again
//   and again. PILCO_FUZZ_SKIP_KNOWN=1 skips the inputs that hit it (noted once).
// * A watchdog: libFuzzer's -timeout handler runs in a signal handler and allocates; when the
//   timer fires inside malloc (a hang that allocates, like the one above) it deadlocks on the
//   allocator's lock and the run never ends. If an input has run PILCO_FUZZ_WATCHDOG_SECONDS
//   (default 20, beyond -timeout=5), a thread writes it to PILCO_FUZZ_ARTIFACT_PREFIX (default
//   the working directory) as timeout-watchdog-<pid> with system calls only and exits with
//   libFuzzer's timeout exit code (70).
#include <cxxabi.h>
#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <atomic>
#include <chrono>
#include <sstream>
#include <thread>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <typeinfo>

#include "pilco/core/error.hpp"
#include "pilco/core/types.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco::fuzz {

inline bool envFlag(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && value[0] != '\0' && std::strcmp(value, "0") != 0;
}

inline bool strict() {
  static const bool on = envFlag("PILCO_FUZZ_STRICT");
  return on;
}

inline bool roundTrip() {
  static const bool on = envFlag("PILCO_FUZZ_ROUNDTRIP");
  return on;
}

inline std::string typeName(const std::type_info& type) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status),
                                              std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

/// A note on stderr, also appended to the file PILCO_FUZZ_NOTES names (if set): in libFuzzer's
/// fork mode the inner processes' stderr is not kept.
inline void note(const std::string& text) {
  std::fprintf(stderr, "[pilco-fuzz] %s\n", text.c_str());
  if (const char* file = std::getenv("PILCO_FUZZ_NOTES"); file != nullptr && file[0] != '\0') {
    const std::string line = text.substr(0, text.find('\n')) + "\n";  // one line per note
    const int fd = open(file, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      (void)!write(fd, line.data(), line.size());
      close(fd);
    }
  }
}

/// An exception outside the readers' documented ones: reported once per type (aborts when strict).
inline void foreignException(const std::exception& e) {
  static std::set<std::string> seen;
  const std::string type = typeName(typeid(e));
  if (seen.insert(type).second || strict()) {
    note("a reader threw " + type + " (not a pilco::Error): " + std::string(e.what()).substr(0, 300));
  }
  if (strict()) std::abort();
}

/// A broken invariant of the harness's own checks (round trips): a finding.
[[noreturn]] inline void fail(const std::string& what) {
  note("FAILED: " + what.substr(0, 2000));
  std::abort();
}

/// Runs `body`, catching the failure modes a reader may throw for bad input.
template <class Body>
void expectAnyOutcome(Body&& body) {
  try {
    body();
  } catch (const pilco::Error&) {
    // InvalidArgument, spec::InputError, IoError, NumericalError: the documented rejections.
  } catch (const std::exception& e) {
    foreignException(e);
  }
}

/// The scenario the files are checked against, loaded once (a harness cannot run without it).
inline const Scenario& contextScenario() {
  static const Scenario scenario = [] {
    const char* path = std::getenv("PILCO_FUZZ_SCENARIO");
    const std::string file = path != nullptr && path[0] != '\0' ? path : PILCO_FUZZ_SCENARIO_FILE;
    try {
      return loadScenario(file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[pilco-fuzz] cannot load the context scenario %s: %s\n", file.c_str(), e.what());
      std::exit(1);
    }
  }();
  return scenario;
}

/// Whether yaml-cpp's LoadAll would loop for ever on `text` (see above): its parser keeps
/// reporting documents without consuming the input (more documents than bytes).
inline bool hitsYamlLoadAllLoop(std::string_view text) {
  struct Ignore : YAML::EventHandler {
    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  };
  std::istringstream in{std::string(text)};
  Ignore ignore;
  try {
    YAML::Parser parser(in);
    for (std::size_t documents = 0; parser.HandleNextDocument(ignore);) {
      if (++documents > text.size() + 1) return true;
    }
  } catch (const YAML::Exception&) {
    // The reader reports it as malformed YAML.
  }
  return false;
}

/// Whether to skip this YAML input: PILCO_FUZZ_SKIP_KNOWN=1 and it hits the known yaml-cpp loop.
inline bool skipKnownYamlHang(std::string_view text) {
  static const bool skip = envFlag("PILCO_FUZZ_SKIP_KNOWN");
  if (!skip || !hitsYamlLoadAllLoop(text)) return false;
  static bool noted = false;
  if (!noted) {
    noted = true;
    note("skipped inputs on which yaml-cpp's LoadAll loops for ever (jbeder/yaml-cpp#1040; "
         "PILCO_FUZZ_SKIP_KNOWN=1)");
  }
  return true;
}

/// The watchdog (see above). Only system calls once it has started.
class Watchdog {
 public:
  static Watchdog& instance() {
    static Watchdog* watchdog = new Watchdog;  // never destroyed: its thread runs to the end
    return *watchdog;
  }
  void begin(const std::uint8_t* data, std::size_t size) {
    data_.store(data, std::memory_order_relaxed);
    size_.store(size, std::memory_order_relaxed);
    start_.store(nowNs(), std::memory_order_release);
  }
  void end() { start_.store(0, std::memory_order_release); }

 private:
  Watchdog() {
    const char* seconds = std::getenv("PILCO_FUZZ_WATCHDOG_SECONDS");
    limitNs_ = static_cast<std::int64_t>((seconds != nullptr ? std::atof(seconds) : 0.0) * 1e9);
    if (limitNs_ <= 0) limitNs_ = 20'000'000'000;
    const char* prefix = std::getenv("PILCO_FUZZ_ARTIFACT_PREFIX");
    path_ = std::string(prefix != nullptr ? prefix : "./") + "timeout-watchdog-" + std::to_string(getpid());
    std::thread([this] { watch(); }).detach();
  }
  static std::int64_t nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  static void say(const char* text) { (void)!write(2, text, std::strlen(text)); }
  [[noreturn]] void fire() {
    say("\n[pilco-fuzz] WATCHDOG: an input ran past PILCO_FUZZ_WATCHDOG_SECONDS (libFuzzer's -timeout "
        "did not end it); writing it to ");
    say(path_.c_str());
    say("\n");
    const int fd = open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      const auto* p = data_.load(std::memory_order_relaxed);
      std::size_t left = size_.load(std::memory_order_relaxed);
      while (left > 0) {
        const ssize_t n = write(fd, p, left);
        if (n <= 0) break;
        p += n;
        left -= static_cast<std::size_t>(n);
      }
      close(fd);
    }
    _exit(70);
  }
  void watch() {
    for (;;) {
      usleep(500'000);
      const std::int64_t start = start_.load(std::memory_order_acquire);
      if (start != 0 && nowNs() - start > limitNs_) fire();
    }
  }
  std::atomic<const std::uint8_t*> data_{nullptr};
  std::atomic<std::size_t> size_{0};
  std::atomic<std::int64_t> start_{0};
  std::int64_t limitNs_ = 0;
  std::string path_;
};

/// Marks the run of one input for the watchdog.
class InputScope {
 public:
  InputScope(const std::uint8_t* data, std::size_t size) { Watchdog::instance().begin(data, size); }
  ~InputScope() { Watchdog::instance().end(); }
  InputScope(const InputScope&) = delete;
  InputScope& operator=(const InputScope&) = delete;
};

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Same shape and the same bits (so -0.0 differs from 0.0).
template <class A, class B>
bool sameBits(const A& a, const B& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Index i = 0; i < a.rows(); ++i) {
    for (Index j = 0; j < a.cols(); ++j) {
      if (std::bit_cast<std::uint64_t>(static_cast<double>(a(i, j))) !=
          std::bit_cast<std::uint64_t>(static_cast<double>(b(i, j)))) {
        return false;
      }
    }
  }
  return true;
}

inline bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }


/// Fails unless `data`, which a reader accepted, is written by `format` and read back by
/// `parse` as the same (`same`); `what` names the format in the message ("model file").
template <class Data, class Format, class Parse, class Same>
void checkRoundTrip(const Data& data, Format format, Parse parse, Same same, const std::string& what) {
  std::string text;
  Data back;
  try {
    text = format(data);
    back = parse(text);
  } catch (const std::exception& e) {
    fail("an accepted " + what + " does not round-trip: " + e.what() + "\n" + text);
  }
  if (!same(data, back)) fail("the " + what + " reads back different:\n" + text);
}

}  // namespace pilco::fuzz
