// libFuzzer harness of the trajectory (CSV) reader: the fuzz bytes are the text of a CSV file,
// parsed as a trajectory (parseCsv, what readCsv does after reading the file) and used as
// `pilco train/predict --data` (trainingData) and `pilco rollout --actions` (actionSequence)
// use it with the context scenario; and parsed once more with MissingValues::Empty (the
// records' tables, e.g. trials.csv). See fuzz_common.hpp for what is caught and what is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/scenario/trajectory.hpp"
#include "pilco/train/training_data.hpp"

namespace {

constexpr const char* kSource = "fuzz.csv";

void checkRoundTrip(const pilco::TrajectoryTable& table, pilco::MissingValues missing) {
  pilco::fuzz::checkRoundTrip(
      table, [&](const pilco::TrajectoryTable& t) { return pilco::formatCsv(t, missing); },
      [&](const std::string& text) { return pilco::parseCsv(text, "round-trip.csv", missing); },
      [](const pilco::TrajectoryTable& a, const pilco::TrajectoryTable& b) {
        return a.columns == b.columns && a.comments == b.comments && pilco::fuzz::sameBits(a.values, b.values);
      },
      "CSV file");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)pilco::fuzz::contextScenario();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pilco::fuzz::InputScope scope(data, size);
  using namespace pilco;
  const std::string_view text = fuzz::asText(data, size);
  const Scenario& scenario = fuzz::contextScenario();
  fuzz::expectAnyOutcome([&] {
    const TrajectoryTable table = parseCsv(text, kSource);
    if (fuzz::roundTrip()) checkRoundTrip(table, MissingValues::Rejected);
    fuzz::expectAnyOutcome([&] { (void)trainingData(scenario, table, kSource); });
    fuzz::expectAnyOutcome([&] { (void)actionSequence(scenario, table, kSource, scenario.learning.horizon); });
    if (table.values.rows() > 0) {
      fuzz::expectAnyOutcome([&] { (void)actionSequence(scenario, table, kSource, table.values.rows()); });
    }
  });
  fuzz::expectAnyOutcome([&] {
    const TrajectoryTable table = parseCsv(text, kSource, MissingValues::Empty);
    if (fuzz::roundTrip()) checkRoundTrip(table, MissingValues::Empty);
  });
  return 0;
}
