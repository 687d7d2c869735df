#pragma once
// What `pilco report` draws, gathered from a run folder (pilco run) or an evaluate output
// folder (pilco evaluate) into one JSON document that the report's page reads:
//
//   {"format": "pilco-report-1", "kind": "run" | "evaluate", "folder": ..., "complete": bool,
//    "notes": [...], "scenario": {name, plant (the effective plant block), dt, horizon, state,
//    angles, controls, max_control, random_rollouts, iterations},
//    "trials": TABLE | null,                       trials.csv (run folders)
//    "trajectories": [{"trial": k, "table": TABLE}],
//    "predictions":  [{"iteration": i, "trial": k, "table": TABLE}],   prediction_<i>.csv
//    "optimisation": [{"iteration": i, "table": TABLE}],               optimisation_<i>.csv
//    "model_errors": [{"iteration": i, "trial": k, "variables": [...], "rmse": [...],
//                      "target_std": [...], "mean_z": [...], "nlpd": [...]}]}
//   TABLE = {"columns": [...], "rows": [[numbers or null], ...]}
//
// An unfinished run is gathered as far as it goes (a missing trials.csv is no trial yet, an
// iteration without its files is not there yet). A folder that is neither kind, or a file that
// is missing or corrupt where the folder says it is there, is an InvalidArgument naming it.
#include <filesystem>
#include <string>
#include <vector>

namespace pilco {

struct ReportSource {
  std::filesystem::path folder;
  /// The scenario of an evaluate folder that holds no scenario.yaml (empty: the folder's).
  std::filesystem::path scenario;
};

/// The data of a summary page (`pilco summary --report`): per configuration of the runs
/// (run_statistics.hpp), its success figures and the median and quartiles of the real cost
/// per trial over its runs:
///   {"format": "pilco-report-1", "kind": "summary", "configurations": [{"name", "runs",
///    "counted", "solved", "success_rate", "success_low", "success_high",
///    "curve": TABLE(trial, runs, median, q1, q3)}]}
[[nodiscard]] std::string summaryData(const std::vector<std::filesystem::path>& runFolders);

/// Throws InvalidArgument unless `folder` is a run folder or an evaluate output folder.
void checkReportFolder(const std::filesystem::path& folder);

/// The JSON document described above.
[[nodiscard]] std::string reportData(const ReportSource& source);

}  // namespace pilco
