// `pilco summary DIR... [--out FILE]`: per configuration of a sweep, or of any run folders, the
// success rate with its 95% Wilson interval, the first solved trial, the interaction time up to
// it, the wall time and the final real cost; a table on stdout and CSV.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "output_paths.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/report/html_report.hpp"
#include "pilco/sweep/run_statistics.hpp"
#include "summary.hpp"

namespace pilco::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDescription =
    "Summarise run folders or sweeps: success rate (95% Wilson interval), first solved trial, interaction and wall time";

struct SummaryOptions {
  std::vector<std::string> folders;
  std::string out;
  std::string report;
};

std::string number(double x, const char* format = "%.3g") {
  if (!std::isfinite(x)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

std::string spread(const Spread& s, const char* format = "%.3g") {
  if (!std::isfinite(s.median)) return "-";
  return number(s.median, format) + " (" + number(s.lower, format) + "-" + number(s.upper, format) + ")";
}

}  // namespace

void printSummaryTable(const std::vector<ConfigurationSummary>& summaries) {
  std::size_t width = 13;
  for (const auto& s : summaries) width = std::max(width, s.configuration.size());
  const int w = static_cast<int>(width);
  std::printf("%-*s %5s %6s %-19s %-17s %-20s %-20s %10s\n", w, "configuration", "runs", "solved",
              "success [95% CI]", "first solved", "interaction s", "wall s", "final cost");
  for (const auto& s : summaries) {
    const std::string rate = std::isfinite(s.successRate)
                                 ? number(100 * s.successRate, "%.0f") + "% [" + number(100 * s.successLow, "%.0f") +
                                       "%, " + number(100 * s.successHigh, "%.0f") + "%]"
                                 : "-";
    const std::string solved = std::to_string(s.solved) + "/" + std::to_string(s.counted);
    std::printf("%-*s %5lld %6s %-19s %-17s %-20s %-20s %10s\n", w, s.configuration.c_str(),
                static_cast<long long>(s.runs), solved.c_str(), rate.c_str(), spread(s.firstSolved, "%.0f").c_str(),
                spread(s.interactionSeconds).c_str(), spread(s.wallSeconds, "%.1f").c_str(),
                number(s.finalRealCost.median).c_str());
  }
  std::printf("median (quartiles); solved/counted: a run still going counts once it is solved or finished\n");
}

std::vector<fs::path> runFoldersOf(const std::vector<std::string>& folders) {
  std::vector<fs::path> runs;
  for (const auto& folder : folders)
    for (const fs::path& run : runFoldersIn(folder)) runs.push_back(run);
  return runs;
}

std::vector<ConfigurationSummary> summariseFolders(const std::vector<std::string>& folders) {
  std::vector<RunOutcome> runs;
  for (const fs::path& run : runFoldersOf(folders)) runs.push_back(readRunOutcome(run));
  return summarise(runs);
}

namespace {

int runSummary(const SummaryOptions& options) {
  const auto log = logger("summary");
  fs::path out = options.out;
  std::error_code ec;
  if (out.empty() && options.folders.size() == 1 && fs::exists(fs::path(options.folders[0]) / "sweep.yaml", ec))
    out = fs::path(options.folders[0]) / "summary.csv";
  if (!out.empty()) requireWritableFile({"--out", out});
  if (!options.report.empty()) requireWritableFile({"--report", options.report});
  const auto summaries = summariseFolders(options.folders);
  printSummaryTable(summaries);
  if (!out.empty()) {
    writeFileAtomically(out, summaryCsv(summaries));
    log->info("summary written to {}", out.string());
  }
  if (!options.report.empty()) {
    writeFileAtomically(options.report, reportHtml(summaryData(runFoldersOf(options.folders))));
    log->info("report written to {} (open it in a web browser)", options.report);
  }
  return kSuccess;
}

}  // namespace

Command setupSummary(CLI::App& parent) {
  auto options = std::make_shared<SummaryOptions>();
  auto* sub = parent.add_subcommand("summary", kDescription);
  sub->footer(
      "Each DIR is a run folder, or a folder of run folders (a sweep folder: DIR/runs/*).\n"
      "Runs are grouped by configuration: the folder's name without -seed<N> (sweep jobs,\n"
      "default run folders), else the scenario's name and the run's --set overrides.\n"
      "Per configuration: runs; solved/counted (counted: finished or solved, so that a run still\n"
      "going is not a failure) with the success rate and its 95% Wilson interval; the median and\n"
      "quartiles of the first solved trial and of the interaction time up to it (solved runs),\n"
      "of the wall time (training, learning and rollouts) and the median final real cost.\n"
      "CSV goes to --out, or to DIR/summary.csv for one sweep folder.");
  sub->add_option("DIR", options->folders, "Run folders or sweep folders")->required()->check(CLI::ExistingDirectory);
  sub->add_option("-o,--out", options->out, "CSV file to write (default: DIR/summary.csv for one sweep folder)");
  sub->add_option("--report", options->report,
                  "Also write an HTML page: per configuration, the median and quartile band of the real cost "
                  "per trial, and the success rate with its interval");
  return {sub, [options] { return runSummary(*options); }};
}

}  // namespace pilco::app
