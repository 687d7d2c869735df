#include "pilco/sweep/run_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pilco/core/error.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string numberField(double x) { return std::isfinite(x) ? formatShortest(x) : std::string(); }

}  // namespace

double quantile(std::vector<double> values, double q) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double position = static_cast<double>(values.size() - 1) * q;
  const auto below = static_cast<std::size_t>(std::floor(position));
  const auto above = static_cast<std::size_t>(std::ceil(position));
  return values[below] + (values[above] - values[below]) * (position - static_cast<double>(below));
}

Spread spreadOf(std::vector<double> values) {
  return {quantile(values, 0.5), quantile(values, 0.25), quantile(values, 0.75)};
}

std::pair<double, double> wilsonInterval(Index successes, Index n) {
  if (n <= 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double denominator = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

RunOutcome readRunOutcome(const fs::path& folder) {
  RunOutcome o;
  o.folder = folder;
  const RunRecord record = readRunRecord(folder);
  o.seed = record.seed;
  const Scenario sc = loadScenario(folder / "scenario.yaml");
  const std::string name = folder.filename().empty() ? folder.parent_path().filename().string() : folder.filename().string();
  const std::string suffix = "-seed" + std::to_string(record.seed);
  if (name.size() > suffix.size() && name.ends_with(suffix)) {
    o.configuration = name.substr(0, name.size() - suffix.size());
  } else {
    o.configuration = sc.name;
    for (const auto& s : record.overrides) o.configuration += " --set " + s;
  }
  o.interactionSeconds = kNaN;
  o.finalRealCost = kNaN;
  const fs::path trialsPath = folder / "trials.csv";
  std::error_code ec;
  if (!fs::exists(trialsPath, ec)) return o;
  const TrajectoryTable t = readCsv(trialsPath, MissingValues::Empty);
  const auto col = [&](const char* column) { return requireColumn(t, column, trialsPath.string()); };
  const Index trial = col("trial"), iteration = col("iteration"), steps = col("steps"), solved = col("solved");
  const Index real = col("real_cost");
  const Index seconds[] = {col("train_seconds"), col("learn_seconds"), col("rollout_seconds")};
  o.trials = t.values.rows();
  double experience = 0;
  Index lastIteration = 0;
  for (Index r = 0; r < t.values.rows(); ++r) {
    experience += t.values(r, steps) * sc.simulator.dt;
    for (const Index c : seconds)
      if (std::isfinite(t.values(r, c))) o.wallSeconds += t.values(r, c);
    lastIteration = std::max(lastIteration, static_cast<Index>(t.values(r, iteration)));
    if (!o.firstSolved && t.values(r, iteration) > 0 && t.values(r, solved) == 1) {
      o.firstSolved = static_cast<Index>(t.values(r, trial));
      o.interactionSeconds = experience;
    }
  }
  if (o.trials > 0) o.finalRealCost = t.values(o.trials - 1, real);
  o.finished = lastIteration >= record.iterations || (record.stopWhenSolved && o.firstSolved.has_value());
  return o;
}

std::vector<fs::path> runFoldersIn(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) throw InvalidArgument(path.string() + ": not a folder");
  if (fs::exists(path / "run.yaml", ec)) return {path};
  std::vector<fs::path> out;
  for (const fs::path& dir : {path, path / "runs"}) {
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_directory() && fs::exists(entry.path() / "run.yaml", ec)) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw InvalidArgument(path.string() + ": holds no run folder (no run.yaml in it, its folders or runs/)");
  return out;
}

std::vector<ConfigurationSummary> summarise(const std::vector<RunOutcome>& runs) {
  std::vector<ConfigurationSummary> out;
  std::vector<std::vector<const RunOutcome*>> members;
  for (const RunOutcome& r : runs) {
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& s) { return s.configuration == r.configuration; });
    if (it == out.end()) {
      out.push_back({});
      out.back().configuration = r.configuration;
      members.emplace_back();
      it = out.end() - 1;
    }
    members[static_cast<std::size_t>(it - out.begin())].push_back(&r);
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    ConfigurationSummary& s = out[k];
    std::vector<double> first, interaction, wall, cost;
    for (const RunOutcome* r : members[k]) {
      ++s.runs;
      if (r->finished || r->firstSolved) ++s.counted;
      if (r->firstSolved) {
        ++s.solved;
        first.push_back(static_cast<double>(*r->firstSolved));
        interaction.push_back(r->interactionSeconds);
      }
      wall.push_back(r->wallSeconds);
      cost.push_back(r->finalRealCost);
    }
    s.successRate = s.counted > 0 ? static_cast<double>(s.solved) / static_cast<double>(s.counted) : kNaN;
    std::tie(s.successLow, s.successHigh) = wilsonInterval(s.solved, s.counted);
    s.firstSolved = spreadOf(first);
    s.interactionSeconds = spreadOf(interaction);
    s.wallSeconds = spreadOf(wall);
    s.finalRealCost = spreadOf(cost);
  }
  return out;
}

std::string summaryCsv(const std::vector<ConfigurationSummary>& summaries) {
  std::string out =
      "configuration,runs,counted,solved,success_rate,success_low,success_high,first_solved_median,"
      "first_solved_q1,first_solved_q3,interaction_seconds_median,interaction_seconds_q1,"
      "interaction_seconds_q3,wall_seconds_median,wall_seconds_q1,wall_seconds_q3,final_real_cost_median\n";
  for (const auto& s : summaries) {
    out += csvField(s.configuration) + "," + std::to_string(s.runs) + "," + std::to_string(s.counted) + "," +
           std::to_string(s.solved);
    for (const double x : {s.successRate, s.successLow, s.successHigh, s.firstSolved.median, s.firstSolved.lower,
                           s.firstSolved.upper, s.interactionSeconds.median, s.interactionSeconds.lower,
                           s.interactionSeconds.upper, s.wallSeconds.median, s.wallSeconds.lower,
                           s.wallSeconds.upper, s.finalRealCost.median})
      out += "," + numberField(x);
    out += "\n";
  }
  return out;
}

}  // namespace pilco
