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
  std::string text;
  pilco::TrajectoryTable back;
  try {
    text = pilco::formatCsv(table, missing);
    back = pilco::parseCsv(text, "round-trip.csv", missing);
  } catch (const std::exception& e) {
    pilco::fuzz::fail(std::string("an accepted CSV file does not round-trip: ") + e.what() + "\n" + text);
  }
  if (back.columns != table.columns || back.comments != table.comments ||
      !pilco::fuzz::sameBits(back.values, table.values)) {
    pilco::fuzz::fail("the CSV file reads back different:\n" + text);
  }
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
