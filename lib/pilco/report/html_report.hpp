#pragma once
// `pilco report`: one self-contained HTML page (no network needed to open it) that draws a run
// folder or an evaluate output folder: the learning curve, the optimiser's progress, the
// predicted against the real cost and state per trial, the model's one-step errors and an
// animation of every trial. Its data are report_data.hpp's JSON, embedded in the page.
#include <filesystem>
#include <string>
#include <string_view>

#include "pilco/report/report_data.hpp"

namespace pilco {

/// The page for `data` (reportData's JSON).
[[nodiscard]] std::string reportHtml(std::string_view data);

/// Gathers `source` and writes its page to `out`, atomically; nothing is written when
/// gathering fails.
void writeReport(const ReportSource& source, const std::filesystem::path& out);

}  // namespace pilco
