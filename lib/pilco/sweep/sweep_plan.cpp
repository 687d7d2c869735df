#include "pilco/sweep/sweep_plan.hpp"

#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/io_error.hpp"
#include "pilco/io/yaml_input.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/scenario/spec.hpp"

namespace pilco {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxJobs = 100000;

class SweepReader {
 public:
  SweepReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& message) const {
    throw InvalidArgument(spec::location(source_, at.Mark()) + ": " +
                          (field.empty() ? std::string() : "field '" + field + "': ") + message);
  }

  /// A value's text as an override takes it: scalars as written, lists and maps in flow style.
  static std::string valueText(const YAML::Node& value) {
    if (value.IsScalar()) return value.Scalar();
    YAML::Emitter out;
    out << YAML::Flow << value;
    return out.c_str();
  }

  std::vector<std::string> overrideList(const YAML::Node& block, const std::string& field) const {
    if (!block.IsMap()) fail(block, field, "expected a map of PATH: VALUE");
    std::vector<std::string> out;
    for (const auto& entry : block) {
      if (entry.second.IsNull()) fail(entry.first, field + "." + entry.first.Scalar(), "no value");
      out.push_back(entry.first.Scalar() + "=" + valueText(entry.second));
    }
    return out;
  }

  std::uint64_t seedValue(const YAML::Node& n, const std::string& field) const {
    const std::string& t = n.IsScalar() ? n.Scalar() : std::string();
    if (t.empty() || t.size() > 20 || t.find_first_not_of("0123456789") != std::string::npos ||
        (t.size() > 1 && t[0] == '0'))
      fail(n, field, "expected a seed (a whole number from 0), got '" + valueText(n) + "'");
    try {
      return std::stoull(t);
    } catch (const std::exception&) {
      fail(n, field, "'" + t + "' is too large for a seed");
    }
  }

  std::string source_;
};

std::string nameText(const std::string& value) {
  std::string out;
  for (const char c : value) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    out += safe ? c : '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "_" : out;
}

std::string lastKey(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

}  // namespace

SweepPlan readSweepPlan(const fs::path& path) {
  SweepPlan plan;
  plan.source = path;
  plan.text = readFile(path, kMaxScenarioFileBytes);
  const std::string source = path.string();
  const SweepReader r(source);
  YAML::Node doc;
  doc = loadYamlDocument(plan.text, source);
  if (!doc.IsMap()) throw InvalidArgument(source + ": expected a sweep (a map with scenarios and seeds)");
  static const std::vector<std::string> kFields{"name", "description", "scenarios", "seeds", "set",
                                                "grid", "variants", "iterations", "stop_when_solved"};
  for (const auto& entry : doc) {
    const std::string key = entry.first.Scalar();
    if (std::find(kFields.begin(), kFields.end(), key) == kFields.end()) {
      std::string allowed;
      for (const auto& f : kFields) allowed += (allowed.empty() ? "" : ", ") + f;
      r.fail(entry.first, key, "unknown field; allowed here: " + allowed);
    }
  }
  const fs::path base = fs::absolute(path).parent_path();

  // Scenarios.
  const YAML::Node scenarios = doc["scenarios"];
  if (!scenarios) throw InvalidArgument(source + ": field 'scenarios' is required (a list of scenario files)");
  std::vector<std::pair<fs::path, YAML::Node>> files;
  if (scenarios.IsScalar()) {
    files.emplace_back(base / scenarios.Scalar(), scenarios);
  } else if (scenarios.IsSequence() && scenarios.size() > 0) {
    for (const auto& s : scenarios) {
      if (!s.IsScalar() || s.Scalar().empty()) r.fail(s, "scenarios", "expected a scenario file's path");
      files.emplace_back(base / s.Scalar(), s);
    }
  } else {
    r.fail(scenarios, "scenarios", "expected a non-empty list of scenario files");
  }

  // Seeds.
  std::vector<std::uint64_t> seeds;
  const YAML::Node seedNode = doc["seeds"];
  if (!seedNode) throw InvalidArgument(source + ": field 'seeds' is required (a list, or {from: A, to: B})");
  if (seedNode.IsSequence()) {
    for (const auto& s : seedNode) seeds.push_back(r.seedValue(s, "seeds"));
  } else if (seedNode.IsMap()) {
    if (!seedNode["from"] || !seedNode["to"] || seedNode.size() != 2)
      r.fail(seedNode, "seeds", "expected {from: A, to: B}");
    const std::uint64_t from = r.seedValue(seedNode["from"], "seeds.from");
    const std::uint64_t to = r.seedValue(seedNode["to"], "seeds.to");
    if (to < from) r.fail(seedNode, "seeds", "'to' is below 'from'");
    if (to - from >= kMaxJobs) r.fail(seedNode, "seeds", "more than " + std::to_string(kMaxJobs) + " seeds");
    for (std::uint64_t s = from; s <= to; ++s) seeds.push_back(s);
  } else {
    r.fail(seedNode, "seeds", "expected a list of seeds or {from: A, to: B}");
  }
  if (seeds.empty()) r.fail(seedNode, "seeds", "the list is empty");
  std::set<std::uint64_t> distinct(seeds.begin(), seeds.end());
  if (distinct.size() != seeds.size()) r.fail(seedNode, "seeds", "a seed appears twice");

  const std::vector<std::string> common = doc["set"] ? r.overrideList(doc["set"], "set") : std::vector<std::string>{};

  // Settings: the grid's combinations, then the variants; one empty setting when neither.
  struct Setting {
    std::string suffix;
    std::vector<std::string> overrides;
    YAML::Node at;
  };
  std::vector<Setting> settings;
  if (const YAML::Node grid = doc["grid"]) {
    if (!grid.IsMap() || grid.size() == 0) r.fail(grid, "grid", "expected a map of PATH: [values...]");
    settings.push_back({"", {}, grid});
    for (const auto& entry : grid) {
      const std::string key = entry.first.Scalar();
      const YAML::Node values = entry.second;
      if (!values.IsSequence() || values.size() == 0)
        r.fail(values, "grid." + key, "expected a non-empty list of values");
      std::vector<Setting> next;
      for (const Setting& s : settings) {
        for (const auto& v : values) {
          Setting t = s;
          t.suffix += "-" + nameText(lastKey(key)) + "-" + nameText(SweepReader::valueText(v));
          t.overrides.push_back(key + "=" + SweepReader::valueText(v));
          t.at.reset(v);  // reset: assigning would overwrite the node the copy shares
          next.push_back(std::move(t));
        }
      }
      settings = std::move(next);
      if (settings.size() > kMaxJobs) r.fail(grid, "grid", "more than " + std::to_string(kMaxJobs) + " combinations");
    }
  }
  if (const YAML::Node variants = doc["variants"]) {
    if (!variants.IsSequence() || variants.size() == 0)
      r.fail(variants, "variants", "expected a non-empty list of {name: ..., set: {PATH: VALUE}}");
    std::size_t k = 0;
    for (const auto& v : variants) {
      ++k;
      const std::string field = "variants." + std::to_string(k - 1);
      if (!v.IsMap() || !v["set"]) r.fail(v, field, "expected {name: ..., set: {PATH: VALUE}}");
      for (const auto& entry : v)
        if (entry.first.Scalar() != "name" && entry.first.Scalar() != "set")
          r.fail(entry.first, field + "." + entry.first.Scalar(), "unknown field; allowed here: name, set");
      std::string name = v["name"] ? v["name"].Scalar() : "variant" + std::to_string(k);
      if (!spec::isSafeName(name)) r.fail(v["name"] ? v["name"] : v, field + ".name", "'" + name + "' is not a safe name (letters, digits, . _ -)");
      settings.push_back({"-" + name, r.overrideList(v["set"], field + ".set"), v});
    }
  }
  if (settings.empty()) settings.push_back({"", {}, doc});

  if (const YAML::Node it = doc["iterations"]) {
    const std::string& t = it.IsScalar() ? it.Scalar() : std::string();
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 6 || t[0] == '0' ||
        std::stoll(t) > static_cast<long long>(limits::kMaxIterations))
      r.fail(it, "iterations", "expected a whole number from 1 to " + std::to_string(static_cast<long long>(limits::kMaxIterations)));
    plan.iterations = std::stoll(t);
  }
  if (const YAML::Node s = doc["stop_when_solved"]) {
    if (!s.IsScalar() || (s.Scalar() != "true" && s.Scalar() != "false"))
      r.fail(s, "stop_when_solved", "expected true or false");
    plan.stopWhenSolved = s.Scalar() == "true";
  }
  if (files.size() * settings.size() * seeds.size() > kMaxJobs)
    throw InvalidArgument(source + ": more than " + std::to_string(kMaxJobs) + " jobs");

  // Expand, loading every scenario with each setting's overrides once (the seed changes nothing
  // a scenario file can get wrong).
  std::map<std::string, std::size_t> names;
  for (const auto& [file, at] : files) {
    for (const Setting& s : settings) {
      std::vector<std::string> overrides = common;
      overrides.insert(overrides.end(), s.overrides.begin(), s.overrides.end());
      std::string name;
      try {
        name = loadScenario(file, overrides).name;
      } catch (const IoError& e) {
        r.fail(at, "scenarios", e.what());
      } catch (const Error& e) {
        r.fail(s.at, "", "the job" + std::string(s.suffix.empty() ? "" : " '" + s.suffix.substr(1) + "'") + " of " +
                             file.string() + " is invalid: " + e.what());
      }
      for (const std::uint64_t seed : seeds) {
        SweepJob job;
        job.configuration = name + s.suffix;
        job.name = job.configuration + "-seed" + std::to_string(seed);
        job.scenario = fs::weakly_canonical(file);
        job.seed = seed;
        job.overrides = overrides;
        if (!names.emplace(job.name, plan.jobs.size()).second)
          r.fail(at, "", "two jobs are named '" + job.name + "' (scenarios with the same name, or grid values "
                         "that read the same); give the scenarios different names or use variants");
        plan.jobs.push_back(std::move(job));
      }
    }
  }
  return plan;
}

std::string jobCommand(const SweepPlan& plan, const SweepJob& job, const fs::path& pilco, const fs::path& folder) {
  std::string c = shellQuoted(pilco.string()) + " run " + shellQuoted(job.scenario.string()) + " --seed " +
                  std::to_string(job.seed);
  for (const auto& o : job.overrides) c += " --set " + shellQuoted(o);
  if (plan.iterations > 0) c += " --iterations " + std::to_string(plan.iterations);
  if (plan.stopWhenSolved) c += " --stop-when-solved";
  c += " --continue --out " + shellQuoted((folder / "runs" / job.name).string());
  c += " >" + shellQuoted((folder / "logs" / (job.name + ".out")).string());
  c += " 2>" + shellQuoted((folder / "logs" / (job.name + ".err")).string());
  return c;
}

std::string slurmScript(const SweepPlan& plan, const fs::path& folder, int cpus) {
  const std::string jobs = (folder / "jobs.txt").string();
  std::string s;
  s += "#!/bin/bash\n";
  s += "# pilco sweep " + plan.source.string() + ": one array task per line of jobs.txt.\n";
  s += "# Submit with: sbatch " + (folder / "slurm.sbatch").string() + "\n";
  s += "#SBATCH --job-name=pilco-sweep\n";
  s += "#SBATCH --array=1-" + std::to_string(plan.jobs.size()) + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
  s += "#SBATCH --output=" + (folder / "logs" / "slurm-%A_%a.out").string() + "\n";
  // Preemption: Slurm sends SIGTERM, pilco run saves what is finished and exits 130; the
  // requeued task continues the run (--continue).
  s += "#SBATCH --requeue\n";
  s += "#SBATCH --signal=B:TERM@60\n";
  s += "set -euo pipefail\n";
  s += "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " + shellQuoted(jobs) + ")\n";
  s += "[[ -n $line ]] || { echo \"no job ${SLURM_ARRAY_TASK_ID} in " + jobs + "\" >&2; exit 2; }\n";
  s += "# pilco's threads: the task's CPUs.\n";
  s += "export PILCO_THREADS=${SLURM_CPUS_PER_TASK:-" + std::to_string(cpus) + "}\n";
  s += "exec bash -c \"$line\"\n";
  return s;
}

}  // namespace pilco
