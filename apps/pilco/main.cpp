// The pilco program: parses the command line, sets up logging, runs the one subcommand given
// and maps failures to exit codes (see ExitCode in command.hpp). The library never prints;
// every message the user sees is written here or by a subcommand.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "options.hpp"
#include "pilco/core/parallel.hpp"
#include "logging.hpp"
#include "pilco/core/allocator.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/io_error.hpp"

#ifndef PILCO_VERSION
#define PILCO_VERSION "0.1.0"  // keep in step with project(VERSION) in the top CMakeLists.txt
#endif

namespace {

using namespace pilco::app;

constexpr const char* kExitCodes =
    "Exit codes: 0 success; 1 a check failed or an unexpected error; 2 invalid command line or "
    "input; 3 waiting for a trial recorded on an external system (pilco run); 4 numerical failure; "
    "130 interrupted by Ctrl-C after saving (pilco run).";

int runGuarded(const Command& command) {
  try {
    return command.run();
  } catch (const pilco::InvalidArgument& e) {
    std::cerr << "pilco " << command.app->get_name() << ": invalid input: " << e.what() << "\n";
    return kUsage;
  } catch (const pilco::IoError& e) {
    // A missing input file or an unwritable output is the user's to fix, like bad input.
    std::cerr << "pilco " << command.app->get_name() << ": " << e.what() << "\n";
    return kUsage;
  } catch (const pilco::NumericalError& e) {
    std::cerr << "pilco " << command.app->get_name() << ": numerical failure: " << e.what() << "\n";
    return kNumerical;
  } catch (const std::exception& e) {
    std::cerr << "pilco " << command.app->get_name() << ": error: " << e.what() << "\n";
    return kFailure;
  } catch (...) {
    std::cerr << "pilco " << command.app->get_name() << ": unknown error\n";
    return kFailure;
  }
}

/// Flushes standard output and turns a failed write (a full disk, a closed pipe, /dev/full)
/// into an error: a command whose output was lost has not succeeded.
int finishStandardOutput(const std::string& command, int code) {
  std::cout.flush();
  errno = 0;
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!failed) return code;
  const int error = errno;
  std::cerr << "pilco" << (command.empty() ? "" : " " + command) << ": cannot write standard output"
            << (error != 0 ? std::string(": ") + std::strerror(error) : std::string()) << "\n";
  return code == kSuccess ? kFailure : code;
}

/// OpenBLAS (the BLAS under Ipopt's MUMPS) picks its kernels by CPU model when it is loaded,
/// and its kernels round differently: on one pendulum seed, the Haswell, SkylakeX and
/// Sandybridge kernels gave three different runs. So that a run's bytes do not depend on the
/// CPU, pilco starts itself again with the Haswell kernels wherever the CPU has AVX2 and FMA
/// (OPENBLAS_CORETYPE is read only at load time); with it set to Haswell already, there is no
/// restart. If the restart fails, the run goes on with the kernels OpenBLAS chose.
void restartWithFixedBlasKernels(char** argv) {
  constexpr const char* kCoreType = "Haswell";
  const char* current = std::getenv("OPENBLAS_CORETYPE");
  if (current != nullptr && std::strcmp(current, kCoreType) == 0) return;
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return;
  if (::setenv("OPENBLAS_CORETYPE", kCoreType, 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

}  // namespace

int main(int argc, char** argv) {
  restartWithFixedBlasKernels(argv);
  pilco::keepFreedMemoryForReuse();
  CLI::App app{"pilco: model-based policy search with Gaussian-process dynamics models (PILCO)",
               "pilco"};
  app.set_version_flag("--version", std::string("pilco ") + PILCO_VERSION,
                       "Print the version and exit");
  std::string logLevel = kDefaultLogLevel;
  app.add_option("--log-level", logLevel, "Verbosity of the log messages on stderr")
      ->check(CLI::IsMember(logLevelNames()))
      ->capture_default_str();
  std::optional<int> threads;
  app.add_option("--threads", threads,
                 "Threads of pilco's own pool (default " + std::to_string(pilco::availableThreads()) +
                     " here: PILCO_THREADS, else SLURM_CPUS_PER_TASK, else the CPUs this process may use)")
      ->check(wholeNumberFrom(1, 4096));
  // Global options are also accepted after the subcommand's name.
  app.fallthrough();
  // At most one subcommand; "none" is reported below, after CLI11 has named any unknown
  // argument (its own "subcommand required" check would hide that).
  app.require_subcommand(0, 1);
  app.footer(kExitCodes);

  const std::vector<Command> commands = {
      setupCheck(app),  setupList(app),  setupSchema(app),   setupRollout(app),
      setupTrain(app),  setupPredict(app), setupLearn(app), setupEvaluate(app), setupRun(app),
      setupReport(app), setupSweep(app), setupSummary(app),
      setupExport(app), setupAct(app), setupCheckGradients(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here with code 0; every usage error becomes kUsage, whatever
    // CLI11's own code for it (105 validation, 106 required, 109 extras, ...).
    return finishStandardOutput("", app.exit(e) == 0 ? kSuccess : kUsage);
  }

  initLogging(logLevel);
  if (threads) pilco::setParallelThreads(*threads);
  for (const auto& command : commands) {
    if (command.app->parsed()) return finishStandardOutput(command.app->get_name(), runGuarded(command));
  }
  std::cerr << "pilco: a subcommand is required\nRun with --help for more information.\n";
  return kUsage;
}
