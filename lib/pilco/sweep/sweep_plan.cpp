#include "pilco/sweep/sweep_plan.hpp"

#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/io_error.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/io/yaml_input.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxJobs = 100000;

[[noreturn]] void fail(const std::string& source, const YAML::Node& at, const std::string& field,
                       const std::string& message) {
  throw spec::InputError(spec::location(source, at.Mark()) + ": " +
                         (field.empty() ? std::string() : "field '" + field + "': ") + message);
}

/// A value's text as an override takes it: scalars as written, lists and maps in flow style.
std::string valueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

/// PATH=VALUE for each entry of a validated map of overrides.
std::vector<std::string> overrideList(const YAML::Node& block) {
  std::vector<std::string> out;
  for (const auto& entry : block) out.push_back(entry.first.Scalar() + "=" + valueText(entry.second));
  return out;
}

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

const spec::Node& sweepSpec() {
  using namespace spec;
  static const NodePtr root = [] {
    const NodePtr overrides = expecting(
        "a map of PATH: VALUE",
        mapOf("overrides: scenario paths, as --set takes them, and their values", any("the value")));
    const NodePtr seedNumber = seed("a seed");
    const NodePtr scenarioFile = expecting("a scenario file's path", string("a scenario file"));
    return object(
        "A pilco sweep: many runs from one file (pilco sweep FILE). One job per scenario x (grid "
        "combination or variant) x seed.",
        {optional("name", string("a name for the sweep")),
         optional("description", string("what the sweep is for")),
         required("scenarios",
                  oneOf("the scenario files, relative to the sweep file",
                        {scenarioFile, array("scenario files", scenarioFile, 1)})),
         required("seeds", expecting("a list of seeds or {from: A, to: B}",
                                     oneOf("the seeds every configuration runs with",
                                           {array("seeds", seedNumber, 1),
                                            object("the seeds from A to B", {required("from", seedNumber),
                                                                             required("to", seedNumber)})}))),
         optional("set", overrides),
         optional("grid", mapOf("jobs for every combination of these values (PATH: [values...])",
                                expecting("a non-empty list of values", array("the values", any("a value"), 1)), 1)),
         optional("variants",
                  array("named sets of overrides, one job each",
                        object("a variant", {optional("name", safeName("its name in the jobs' names (default: variantK)")),
                                             required("set", overrides)}),
                        1)),
         optional("iterations", integer("pilco run --iterations for every job (default: each scenario's learning.iterations)",
                                        {1.0, static_cast<double>(limits::kMaxIterations)})),
         optional("stop_when_solved", boolean("pilco run --stop-when-solved for every job", false))});
  }();
  return *root;
}

std::string sweepJsonSchema() {
  return spec::toJsonSchema(sweepSpec(), "pilco sweep file", "https://pilco.invalid/schemas/sweep.schema.json");
}

SweepPlan readSweepPlan(const fs::path& path) {
  SweepPlan plan;
  plan.source = path;
  plan.text = readFile(path, kMaxScenarioFileBytes);
  const std::string source = path.string();
  const YAML::Node doc = loadYamlDocument(plan.text, source);
  // The shapes, types and bounds; what follows reads the checked file (with its positions) and
  // checks what the spec cannot: seeds twice, too many jobs, scenarios that do not load.
  const YAML::Node checked = spec::validate(doc, sweepSpec(), source);
  const fs::path base = fs::absolute(path).parent_path();

  std::vector<std::pair<fs::path, YAML::Node>> files;
  const YAML::Node scenarios = doc["scenarios"];
  if (scenarios.IsScalar()) {
    files.emplace_back(base / scenarios.Scalar(), scenarios);
  } else {
    for (const auto& s : scenarios) files.emplace_back(base / s.Scalar(), s);
  }

  std::vector<std::uint64_t> seeds;
  const YAML::Node seedNode = doc["seeds"];
  const auto seedOf = [](const YAML::Node& n) { return std::stoull(n.Scalar()); };
  if (seedNode.IsSequence()) {
    for (const auto& s : seedNode) seeds.push_back(seedOf(s));
  } else {
    const std::uint64_t from = seedOf(seedNode["from"]), to = seedOf(seedNode["to"]);
    if (to < from) fail(source, seedNode, "seeds", "'to' is below 'from'");
    if (to - from >= kMaxJobs) fail(source, seedNode, "seeds", "more than " + std::to_string(kMaxJobs) + " seeds");
    for (std::uint64_t s = from; s <= to; ++s) seeds.push_back(s);
  }
  std::set<std::uint64_t> distinct(seeds.begin(), seeds.end());
  if (distinct.size() != seeds.size()) fail(source, seedNode, "seeds", "a seed appears twice");

  const std::vector<std::string> common = doc["set"] ? overrideList(doc["set"]) : std::vector<std::string>{};

  // Settings: the grid's combinations, then the variants; one empty setting when neither.
  struct Setting {
    std::string suffix;
    std::vector<std::string> overrides;
    YAML::Node at;
  };
  std::vector<Setting> settings;
  if (const YAML::Node grid = doc["grid"]) {
    settings.push_back({"", {}, grid});
    for (const auto& entry : grid) {
      const std::string key = entry.first.Scalar();
      std::vector<Setting> next;
      for (const Setting& s : settings) {
        for (const auto& v : entry.second) {
          Setting t = s;
          t.suffix += "-" + nameText(lastKey(key)) + "-" + nameText(valueText(v));
          t.overrides.push_back(key + "=" + valueText(v));
          t.at.reset(v);  // reset: assigning would overwrite the node the copy shares
          next.push_back(std::move(t));
        }
      }
      settings = std::move(next);
      if (settings.size() > kMaxJobs) fail(source, grid, "grid", "more than " + std::to_string(kMaxJobs) + " combinations");
    }
  }
  if (const YAML::Node variants = doc["variants"]) {
    std::size_t k = 0;
    for (const auto& v : variants) {
      ++k;
      const std::string name = v["name"] ? v["name"].Scalar() : "variant" + std::to_string(k);
      settings.push_back({"-" + name, overrideList(v["set"]), v});
    }
  }
  if (settings.empty()) settings.push_back({"", {}, doc});

  if (checked["iterations"]) plan.iterations = checked["iterations"].as<Index>();
  plan.stopWhenSolved = checked["stop_when_solved"].as<bool>();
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
        fail(source, at, "scenarios", e.what());
      } catch (const Error& e) {
        fail(source, s.at, "", "the job" + std::string(s.suffix.empty() ? "" : " '" + s.suffix.substr(1) + "'") + " of " +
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
          fail(source, at, "", "two jobs are named '" + job.name + "' (scenarios with the same name, or grid values "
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
