// `pilco report DIR [--out FILE] [--scenario SCENARIO]`: one self-contained HTML page that
// draws a run folder (pilco run) or an evaluate output folder (pilco evaluate).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "output_paths.hpp"
#include "pilco/report/html_report.hpp"

namespace pilco::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDescription =
    "Write an HTML report of a run or evaluate folder: learning curve, optimisation, predictions, animations";

struct ReportOptions {
  std::string folder;
  std::string out;
  std::string scenario;
};

int runReport(const ReportOptions& options) {
  const auto log = logger("report");
  checkReportFolder(options.folder);  // before the output: its folder is DIR by default
  const fs::path out = options.out.empty() ? fs::path(options.folder) / "report.html" : fs::path(options.out);
  const NamedPath output{"--out", out};
  std::vector<NamedPath> inputs;
  if (!options.scenario.empty()) inputs.push_back({"--scenario", options.scenario});
  std::error_code ec;
  if (fs::is_directory(options.folder, ec)) {
    for (const auto& entry : fs::directory_iterator(options.folder, ec))
      if (entry.path().filename() != "report.html") inputs.push_back({"DIR", entry.path()});
  }
  refuseOutputThatIsAnInput(output, inputs);
  requireWritableFile(output);
  writeReport({options.folder, options.scenario}, out);
  log->info("report written to {} (open it in a web browser)", out.string());
  return kSuccess;
}

}  // namespace

Command setupReport(CLI::App& parent) {
  auto options = std::make_shared<ReportOptions>();
  auto* sub = parent.add_subcommand("report", kDescription);
  sub->footer(
      "Draws, from the files of DIR, one HTML page that opens offline in any web browser:\n"
      "  - the learning curve: predicted J and real cost per trial against the interaction time\n"
      "  - the model's one-step errors per iteration, on the trial it was not trained on\n"
      "  - per trial: the policy optimisation's progress (optimisation_<i>.csv), the predicted\n"
      "    immediate cost (mean +- 2 std) and state marginals (95%) against the real ones, and\n"
      "    an animation of the trial with play, pause and a time scrubber\n"
      "Each chart exports its data as CSV and itself as PNG or SVG (the ... menu).\n"
      "An unfinished run is drawn as far as it goes. An evaluate folder is drawn with the\n"
      "scenario it holds (scenario.yaml), or --scenario for folders written without one.");
  sub->add_option("DIR", options->folder, "Run folder (pilco run) or output folder of pilco evaluate")->required();
  sub->add_option("-o,--out", options->out, "HTML file to write (default: DIR/report.html)");
  sub->add_option("--scenario", options->scenario,
                  "Scenario of an evaluate folder that holds no scenario.yaml")
      ->check(CLI::ExistingFile);
  return {sub, [options] { return runReport(*options); }};
}

}  // namespace pilco::app
