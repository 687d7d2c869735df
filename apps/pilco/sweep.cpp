// `pilco sweep SWEEP.yaml [--out DIR]`: expands a sweep file into one `pilco run` per job,
// writes the job list and a Slurm array script, and runs the jobs through GNU parallel (or
// submits them to Slurm). Run again, it continues: finished runs end at once, interrupted ones
// resume.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <optional>
#include <sys/wait.h>
#include <unistd.h>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "output_paths.hpp"
#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/folder_lock.hpp"
#include "pilco/sweep/sweep_plan.hpp"
#include "summary.hpp"

namespace pilco::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDescription = "Run a sweep file's jobs (scenarios x settings x seeds) through GNU parallel or Slurm";

struct SweepOptions {
  std::string file;
  std::string out;
  std::optional<Index> jobs;
  std::string scheduler = "parallel";
  bool wait = false;
};

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string all = path;
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t end = std::min(all.find(':', start), all.size());
    const fs::path candidate = fs::path(all.substr(start, end - start)) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

int exitCodeOf(int status) {
  if (status == -1) return 127;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

int runSweep(const SweepOptions& options) {
  const auto log = logger("sweep");
  const SweepPlan plan = readSweepPlan(options.file);
  const fs::path folder = fs::absolute(options.out.empty() ? fs::path("sweeps") / fs::path(options.file).stem()
                                                           : fs::path(options.out));
  const int cores = availableThreads();
  const Index jobs = std::min<Index>(options.jobs.value_or(cores), static_cast<Index>(plan.jobs.size()));
  const int threads = std::max(1, cores / static_cast<int>(std::max<Index>(jobs, 1)));
  if (options.scheduler == "parallel" && !onPath("parallel"))
    throw InvalidArgument("GNU parallel is not installed (Debian: parallel); --scheduler none writes the job list only");
  if (options.scheduler == "slurm" && !onPath("sbatch"))
    throw InvalidArgument("sbatch is not on PATH; --scheduler none writes the job list and the Slurm script only");
  requireWritableFolder({"--out", folder});
  fs::create_directories(folder);
  const FolderLock lock(folder);  // one sweep command at a time writes here
  const fs::path planCopy = folder / "sweep.yaml";
  std::error_code ec;
  if (fs::exists(planCopy, ec)) {
    if (readFile(planCopy) != plan.text)
      throw InvalidArgument(folder.string() + " holds another sweep (its sweep.yaml differs from " + options.file +
                            "); choose another --out");
    log->info("continuing the sweep in {}: finished runs are skipped, interrupted ones resume", folder.string());
  }
  fs::create_directories(folder / "runs");
  fs::create_directories(folder / "logs");
  const fs::path pilco = fs::read_symlink("/proc/self/exe");
  std::string list;
  for (const SweepJob& job : plan.jobs) list += jobCommand(plan, job, pilco, folder) + "\n";
  writeFileAtomically(planCopy, plan.text);
  writeFileAtomically(folder / "jobs.txt", list);
  writeFileAtomically(folder / "slurm.sbatch", slurmScript(plan, folder, threads));
  log->info("{} from {}: {} in {}", counted(plan.jobs.size(), "job"), options.file, "jobs.txt, slurm.sbatch",
            folder.string());

  if (options.scheduler == "none") {
    log->info("run them with: PILCO_THREADS={} parallel -j {} -a {}", threads, jobs, (folder / "jobs.txt").string());
    log->info("or on a Slurm cluster: sbatch {}", (folder / "slurm.sbatch").string());
    return kSuccess;
  }
  if (options.scheduler == "slurm") {
    const std::string command = std::string("sbatch") + (options.wait ? " --wait" : "") + " " +
                                shellQuoted((folder / "slurm.sbatch").string());
    log->info("submitting: {}", command);
    const int code = exitCodeOf(std::system(command.c_str()));
    if (code != 0) {
      log->error("sbatch exited with code {}", code);
      return kFailure;
    }
    if (!options.wait) {
      log->info("submitted; `pilco summary {}` once the jobs are done", folder.string());
      return kSuccess;
    }
  } else {
    log->info("running {} at a time with {} each (GNU parallel; logs in {})", counted(jobs, "job"),
              counted(threads, "thread"), (folder / "logs").string());
    const std::string command = "PILCO_THREADS=" + std::to_string(threads) + " parallel --will-cite --jobs " +
                                std::to_string(jobs) + " --joblog " + shellQuoted((folder / "parallel.log").string()) +
                                " --arg-file " + shellQuoted((folder / "jobs.txt").string());
    const int code = exitCodeOf(std::system(command.c_str()));
    if (code != 0) {
      log->error("{} did not finish (GNU parallel exited with {}); see {} and the runs' logs; run the sweep again to "
                 "continue",
                 code >= 1 && code <= 100 ? counted(code, "job") : std::string("some jobs"), code,
                 (folder / "parallel.log").string());
      printSummaryTable(summariseFolders({folder.string()}));
      return kFailure;
    }
  }
  const auto summaries = summariseFolders({folder.string()});
  printSummaryTable(summaries);
  writeFileAtomically(folder / "summary.csv", summaryCsv(summaries));
  log->info("summary written to {}", (folder / "summary.csv").string());
  return kSuccess;
}

}  // namespace

Command setupSweep(CLI::App& parent) {
  auto options = std::make_shared<SweepOptions>();
  auto* sub = parent.add_subcommand("sweep", kDescription);
  sub->footer(
      "A sweep file lists scenario files, seeds and settings (a grid of --set values, or named\n"
      "variants); see the README, \"Sweeps\". Every job's scenario is checked with its settings\n"
      "before anything runs. DIR gets:\n"
      "  sweep.yaml     the sweep file (a second, different sweep into DIR is refused)\n"
      "  jobs.txt       one `pilco run ... --continue` command per job\n"
      "  slurm.sbatch   a Slurm job array, one task per line of jobs.txt (sbatch it on a cluster)\n"
      "  runs/<job>/    each job's run folder; logs/<job>.out, .err its output\n"
      "  summary.csv    the summary once the jobs are done (pilco summary DIR)\n"
      "Locally, GNU parallel runs --jobs jobs at a time, each with cores / jobs threads.\n"
      "Run again, a sweep continues: finished runs end at once, interrupted ones resume.");
  sub->add_option("SWEEP", options->file, "Sweep file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--out", options->out, "Sweep folder (default: sweeps/<sweep file name>)");
  sub->add_option("-j,--jobs", options->jobs, "Jobs at a time with GNU parallel (default: the cores)")
      ->check(wholeNumberFrom(1, 4096));
  sub->add_option("--scheduler", options->scheduler,
                  "parallel: run here with GNU parallel; slurm: submit slurm.sbatch with sbatch; none: write the "
                  "files only")
      ->check(CLI::IsMember({"parallel", "slurm", "none"}))
      ->capture_default_str();
  sub->add_flag("--wait", options->wait, "With --scheduler slurm: wait for the jobs, then print the summary");
  return {sub, [options] { return runSweep(*options); }};
}

}  // namespace pilco::app
