#include "pilco/scenario/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/io/yaml_input.hpp"
#include "pilco/moments/trig.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/plant/expression_ode.hpp"
#include "pilco/scenario/overrides.hpp"
#include "pilco/scenario/registry.hpp"

namespace pilco {

namespace {

using spec::Range;

constexpr Range kPositive{0.0, std::nullopt, true, false};
constexpr Range kNonNegative{0.0, std::nullopt, false, false};

spec::NodePtr names(std::string description, std::optional<YAML::Node> def = {}) {
  return spec::array(std::move(description), spec::string("a variable name"), std::nullopt,
                     std::nullopt, std::move(def));
}

YAML::Node emptyList() { return YAML::Node(YAML::NodeType::Sequence); }

spec::NodePtr buildScenarioSpec() {
  using spec::optional;
  using spec::required;
  const std::vector<spec::Property> plantKeys{
      required("sampling_time", spec::number("sampling time dt [s]: the control is chosen every dt",
                                                Range{0.0, limits::kMaxSamplingTime, true, false})),
      optional("control_hold",
               spec::string("how the control acts between samples: zoh (held constant), foh "
                            "(ramps from the previous control over hold_time), lag (first-order "
                            "lag with time constant hold_time)",
                            {"zoh", "foh", "lag"}, std::string("zoh"))),
      optional("hold_time",
               spec::number("foh rise time (<= sampling_time) or lag time constant [s]; "
                            "default: the sampling time",
                            Range{0.0, limits::kMaxSamplingTime, true, false})),
      optional("ode_relative_tolerance",
               spec::number("relative tolerance of the Dormand-Prince integrator",
                            Range{limits::kMinOdeRelativeTolerance, 1.0}, 1e-12)),
      optional("ode_absolute_tolerance",
               spec::number("absolute tolerance of the Dormand-Prince integrator",
                            Range{limits::kMinOdeAbsoluteTolerance, 1.0}, 1e-12)),
      required("measurement_noise_std",
               spec::numbers("standard deviation of the Gaussian noise on each observed ODE "
                             "state, in the plant's state order",
                             kNonNegative, 1)),
      optional("constraints",
               spec::array("state bounds; a rollout ends when a state leaves its bounds",
                           spec::object("a bound on one ODE state",
                                        {required("state", spec::string("an ODE state name")),
                                         required("min", spec::number("lower bound")),
                                         required("max", spec::number("upper bound"))}),
                           std::nullopt, std::nullopt, emptyList()))};

  const std::vector<spec::Property> properties{
      optional("name", spec::safeName("a name for the scenario, part of the default run folder's name "
                                        "(default: the file name without extension)")),
      optional("description", spec::string("free text")),
      optional("seed", spec::integer("seed of every random draw (start states, noise, random "
                                     "actions, initial policy); --seed overrides it",
                                     Range{0.0, 9007199254740991.0}, 1)),
      required("plant", plants().choiceSpec("the system to control", plantKeys)),
      required("indices",
               spec::object(
                   "the state variables by name; sin(a) and cos(a) name the sin/cos of an angle a",
                   {required("state", names("the variables the dynamics model predicts and the "
                                            "cost sees, in order (the original's dyno)")),
                    optional("angles", names("which of them are angles, represented by their sin "
                                             "and cos (the original's angi)",
                                             emptyList())),
                    required("dynamics_inputs",
                             names("inputs of the dynamics model, from the state and the "
                                   "sin/cos of its angles; the control is appended (dyni)")),
                    required("policy_inputs", names("inputs of the policy, likewise (poli)")),
                    required("difference_targets",
                             names("state variables learned as differences x_{t+1} - x_t (difi)"))})),
      required("start",
               spec::object("the start distribution, Gaussian over the ODE states",
                            {required("mean", spec::numbers("mean, in the plant's state order")),
                             required("std", spec::numbers("standard deviations (independent)",
                                                           kNonNegative)),
                             optional("extra_means",
                                      spec::matrix("further start means, one row each in the "
                                                   "plant's state order, with the same std: the "
                                                   "policy's expected cost is averaged over all "
                                                   "start means (the original's K); rollouts "
                                                   "start from the first distribution",
                                                   YAML::Load("[]")))})),
      required("policy", policies().choiceSpec("the controller")),
      required("cost", costs().choiceSpec("the immediate cost of a state", commonCostKeys())),
      required("dynmodel", dynamicsModels().choiceSpec("the learned dynamics model")),
      required(
          "learning",
          spec::object(
              "the learning loop",
              {required("horizon", spec::integer("prediction and rollout horizon H in steps "
                                                 "(the original's T / dt)",
                                                 Range{1.0, limits::kMaxHorizon})),
               optional("random_rollouts",
                        spec::integer("rollouts with random actions before learning (J)",
                                      Range{1.0, limits::kMaxRandomRollouts}, 1)),
               optional("random_action_scale",
                        spec::number("random actions are drawn uniformly within this fraction "
                                     "of policy.max_control (the unicycle's original: 0.2, so "
                                     "that its random rollouts do not fall at once)",
                                     Range{0.0, 1.0, true, false}, 1.0)),
               required("iterations", spec::integer("learning iterations (N)", Range{1.0, limits::kMaxIterations})),
               optional("optimiser",
                        spec::defaultedObject(
                            "policy optimisation (Ipopt, limited-memory quasi-Newton)",
                            {optional("max_iterations",
                                      spec::integer("maximum iterations per policy optimisation",
                                                    Range{1.0, limits::kMaxOptimiserIterations}, 150)),
                             optional("max_evaluations",
                                      spec::integer("evaluations of the expected cost allowed per "
                                                    "policy optimisation (the original's negative "
                                                    "opt.length); 0: max_iterations x "
                                                    "evaluations_per_iteration",
                                                    Range{0.0, limits::kMaxOptimiserEvaluations}, 0)),
                             optional("tolerance",
                                      spec::number("convergence tolerance", kPositive, 1e-6)),
                             optional("memory",
                                      spec::integer("number of quasi-Newton updates kept",
                                                    Range{1.0, limits::kMaxMemory}, 100)),
                             optional("quasi_newton_scaling",
                                      spec::string("scale sigma of the quasi-Newton start matrix "
                                                   "sigma I from the last step s and gradient "
                                                   "change y: step (s'y / s's, Ipopt's scalar1) "
                                                   "or gradient (y'y / s'y, scalar2: fewer "
                                                   "evaluations per iteration)",
                                                   {"step", "gradient"}, "step")),
                             optional("evaluations_per_iteration",
                                      spec::integer("evaluations of the expected cost allowed per "
                                                    "iteration (the original's MFEPLS): a line "
                                                    "search that needs more ends the optimisation "
                                                    "(status Line_Search_Stalled), and it stops "
                                                    "after max_iterations x this many in all",
                                                    Range{1.0, limits::kMaxEvaluationsPerIteration}, 30)),
                             optional("stall_iterations",
                                      spec::integer("stop when the best J improved by less than "
                                                    "stall_tolerance (relative) over this many "
                                                    "iterations (0: never)",
                                                    Range{0.0, limits::kMaxOptimiserIterations}, 20)),
                             optional("stall_tolerance",
                                      spec::number("relative improvement of the best J over "
                                                   "stall_iterations below which the "
                                                   "optimisation stops",
                                                   Range{0.0, std::nullopt}, 1e-4)),
                             optional("max_seconds",
                                      spec::number("wall-time cap of one policy optimisation in "
                                                   "seconds (0: none)",
                                                   Range{0.0, std::nullopt}, 0.0)),
                             optional("max_step",
                                      spec::number("largest change of any policy parameter in "
                                                   "one iteration (0: none): Ipopt's "
                                                   "quasi-Newton step is cut back to it, so "
                                                   "that a direction of little curvature (an "
                                                   "RBF policy's length-scales) cannot carry "
                                                   "the policy off in one step",
                                                   Range{0.0, std::nullopt}, 10.0)),
                             optional("max_length_scale",
                                      spec::number("upper bound on the RBF policy's length-scales "
                                                   "during policy optimisation, in each input's "
                                                   "units (0: none); a start policy with longer "
                                                   "ones starts at the bound. A length-scale far "
                                                   "beyond an input's range makes the policy "
                                                   "blind to it, with a gradient too small to "
                                                   "bring it back",
                                                   Range{0.0, std::nullopt}, 0.0)),
                             optional("skip_predicted_rejections",
                                      spec::boolean("refuse, without computing J, the line "
                                                    "search's trial points that the quadratic "
                                                    "through J and its slope at the iterate and "
                                                    "J at the last rejected trial point predicts "
                                                    "to raise J; the optimiser then halves its "
                                                    "step as for a point beyond max_step (none "
                                                    "with parameter_bounds or max_length_scale)",
                                                    true)),
                             optional("restart_when_stuck",
                                      spec::boolean("when the search from the previous policy "
                                                    "ends where it began (J changed by less "
                                                    "than 1e-9 of itself: a flat cost, a "
                                                    "stationary start), search again from a "
                                                    "fresh random policy and keep the lower J",
                                                    true)),
                             optional("fresh_starts",
                                      spec::integer("policy searches per iteration from fresh "
                                                    "random policies (drawn as the initial "
                                                    "policy is, from the run's seed), beside the "
                                                    "one from the previous policy; they run in "
                                                    "parallel and the lowest J on the model wins "
                                                    "(but see fresh_start_margin)",
                                                    Range{0.0, limits::kMaxFreshStarts}, 0)),
                             optional("fresh_starts_until_solved",
                                      spec::boolean("pilco run: search from fresh random "
                                                    "policies (fresh_starts) only until a trial "
                                                    "of a learned policy has solved the task; "
                                                    "from then on, from the previous policy "
                                                    "alone",
                                                    false)),
                             optional("fresh_start_margin",
                                      spec::number("a fresh start's policy replaces the "
                                                   "previous policy's search result only when "
                                                   "its J is lower by more than this fraction "
                                                   "of the previous one's (0: the lowest J "
                                                   "wins)",
                                                   Range{0.0, 1.0, false, true}, 0.0))})),
               optional("parameter_bounds",
                        spec::object("box bounds on every policy parameter during policy "
                                     "optimisation (default: none)",
                                     {required("min", spec::number("lower bound")),
                                      required("max", spec::number("upper bound"))})),
               optional("success",
                        spec::defaultedObject(
                            "when a trial counts as solved: no state constraint ended the rollout, "
                            "and over the last over_last seconds of the horizon the immediate cost "
                            "of the noise-free (latent) state stays below cost_below and every "
                            "variable named in states within its bounds",
                            {optional("cost_below",
                                      spec::number("cost threshold (1 for a saturating cost: any "
                                                   "state passes)",
                                                   kPositive, 0.2)),
                             optional("at_width",
                                      spec::number("width of the saturating cost at which "
                                                   "cost_below is meant (0: cost.width itself): "
                                                   "the threshold is converted to cost.width, so "
                                                   "a wider cost for the policy search keeps the "
                                                   "task's test, e.g. the original's 0.2 at its "
                                                   "width",
                                                   kNonNegative, 0.0)),
                             optional("over_last", spec::number("seconds at the end of the "
                                                                "horizon", kPositive, 1.0)),
                             optional("states",
                                      spec::array("bounds that variables of the noise-free state "
                                                  "keep over the last over_last seconds (e.g. a "
                                                  "unicycle's roll and pitch: upright)",
                                                  spec::object("a bound on one variable",
                                                               {required("state", spec::string("a variable of the plant")),
                                                                required("min", spec::number("lower bound")),
                                                                required("max", spec::number("upper bound"))}),
                                                  std::nullopt, std::nullopt, emptyList()))}))}))};
  return spec::object("a pilco scenario file", properties);
}

// --- semantic checks, with positions ---------------------------------------------------------

struct Checker {
  const std::string& source;
  const YAML::Node& raw;

  /// The mark of the node at `path` in the file as written (or of its nearest ancestor).
  [[nodiscard]] YAML::Mark markOf(std::initializer_list<std::string> path,
                                  std::optional<std::size_t> item = {}) const {
    YAML::Mark mark = raw.Mark();
    YAML::Node current = raw;
    for (const auto& key : path) {
      if (!current.IsMap() || !current[key]) return mark;
      current = current[key];
      mark = current.Mark();
    }
    if (item && current.IsSequence() && *item < current.size()) mark = current[*item].Mark();
    return mark;
  }

  [[noreturn]] void fail(std::initializer_list<std::string> path, const std::string& field,
                         const std::string& message, std::optional<std::size_t> item = {}) const {
    throw spec::InputError(spec::location(source, markOf(path, item)) + ": field '" + field +
                           "': " + message);
  }
};

std::vector<std::string> readNames(const YAML::Node& node) {
  std::vector<std::string> out;
  for (const auto& n : node) out.push_back(n.Scalar());
  return out;
}


Index indexOf(const std::vector<std::string>& list, const std::string& name) {
  const auto it = std::find(list.begin(), list.end(), name);
  return it == list.end() ? -1 : static_cast<Index>(it - list.begin());
}


/// A list of {state, min, max} bounds on variables of `names` (a `kind` in messages) at `path`.
std::vector<StateBound> readBounds(const Checker& check, const YAML::Node& list,
                                   std::initializer_list<std::string> path, const std::string& field,
                                   const std::vector<std::string>& names, const std::string& kind) {
  std::vector<StateBound> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = field + "[" + std::to_string(i) + "]";
    const std::string name = list[i]["state"].Scalar();
    const Index p = indexOf(names, name);
    if (p < 0) {
      check.fail(path, item + ".state",
                 "unknown " + kind + " '" + name + "'; expected one of: " + spec::joinNames(names), i);
    }
    const double lo = list[i]["min"].as<double>(), hi = list[i]["max"].as<double>();
    if (!(lo < hi)) check.fail(path, item, "min must be below max", i);
    out.push_back({p, lo, hi});
  }
  return out;
}

/// Resolves a list of names against `universe`; every name must be there, none twice.
std::vector<Index> resolve(const Checker& check, const std::vector<std::string>& list,
                           const std::vector<std::string>& universe, const std::string& key,
                           const std::string& universeName) {
  std::vector<Index> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = "indices." + key + "[" + std::to_string(i) + "]";
    if (!seen.insert(list[i]).second) {
      check.fail({"indices", key}, field, "'" + list[i] + "' appears twice", i);
    }
    const Index p = indexOf(universe, list[i]);
    const std::string& name = list[i];
    const bool augmentedUniverse = key == "dynamics_inputs" || key == "policy_inputs";
    if (p < 0 && augmentedUniverse && (name.rfind("sin(", 0) == 0 || name.rfind("cos(", 0) == 0) &&
        name.back() == ')') {
      const std::string inner = name.substr(4, name.size() - 5);
      if (indexOf(universe, inner) >= 0) {
        check.fail({"indices", key}, field,
                   "unknown variable '" + name + "': '" + inner +
                       "' is not among indices.angles, so it has no sin/cos",
                   i);
      }
    }
    if (p < 0) {
      check.fail({"indices", key}, field,
                 "unknown variable '" + list[i] + "'; expected one of " + universeName + ": " +
                     spec::joinNames(universe),
                 i);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

const spec::Node& scenarioSpec() {
  static const spec::NodePtr root = buildScenarioSpec();
  return *root;
}

namespace {

std::string jsonList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + spec::jsonQuote(items[i]);
  return out + "]";
}

std::string exactly(std::size_t n) {
  return "\"minItems\": " + std::to_string(n) + ", \"maxItems\": " + std::to_string(n);
}

/// What the plant type fixes: the lengths of the per-state and per-control lists and the
/// variable names the indices may use.
std::string plantRule(const std::string& type) {
  YAML::Node block(YAML::NodeType::Map);
  block["type"] = type;
  const auto& top = scenarioSpec().properties;
  const spec::Node& plantSpec = *std::find_if(top.begin(), top.end(), [](const spec::Property& p) {
                                   return p.name == "plant";
                                 })->spec;
  YAML::Node filled;
  for (const auto& [name, alternative] : plantSpec.alternatives) {
    if (name == type) {
      // Only the plant's own keys matter here; the common ones get placeholders.
      block["sampling_time"] = "1";
      block["measurement_noise_std"].push_back("0");
      filled = spec::validate(block, *alternative, "(defaults)");
    }
  }
  const auto dynamics = plants().find(type).build(filled, NoContext{});
  const std::vector<std::string> ode = dynamics->stateNames();
  std::vector<std::string> full = ode;
  for (const auto& a : dynamics->augmentedNames()) full.push_back(a);
  std::vector<std::string> augmented = full;
  for (const auto& v : full) {
    augmented.push_back("sin(" + v + ")");
    augmented.push_back("cos(" + v + ")");
  }
  const std::size_t n = ode.size(), nu = static_cast<std::size_t>(dynamics->controlDim());
  const auto names = [](const std::vector<std::string>& allowed) {
    return "{\"uniqueItems\": true, \"items\": {\"enum\": " + jsonList(allowed) + "}}";
  };
  return "{\"if\": {\"required\": [\"plant\"], \"properties\": {\"plant\": {\"required\": "
         "[\"type\"], \"properties\": {\"type\": {\"const\": " + spec::jsonQuote(type) + "}}}}},\n"
         "   \"then\": {\"properties\": {\n"
         "     \"plant\": {\"properties\": {\"measurement_noise_std\": {" + exactly(n) +
         "}, \"constraints\": {\"items\": {\"properties\": {\"state\": {\"enum\": " + jsonList(ode) +
         "}}}}}},\n"
         "     \"start\": {\"properties\": {\"mean\": {" + exactly(n) + "}, \"std\": {" + exactly(n) + "}}},\n"
         "     \"policy\": {\"properties\": {\"max_control\": {" + exactly(nu) + "}}},\n"
         "     \"indices\": {\"properties\": {\"state\": " + names(full) + ", \"angles\": " + names(full) +
         ",\n       \"dynamics_inputs\": " + names(augmented) + ",\n       \"policy_inputs\": " +
         names(augmented) + ",\n       \"difference_targets\": " + names(full) + "}}}}}";
}

}  // namespace

std::string scenarioJsonSchema() {
  std::vector<std::string> rules;
  for (const auto& entry : plants().entries()) {
    // Plants whose variables come from the file (linear_system) fix nothing in advance.
    if (!entry.block->properties.empty() && entry.block->properties[0].required) continue;
    rules.push_back(plantRule(entry.type));
  }
  return spec::toJsonSchema(scenarioSpec(), "pilco scenario file",
                            "https://pilco.invalid/schemas/scenario.schema.json", rules);
}

namespace {

Scenario scenarioFromDocument(const YAML::Node& raw, const std::string& source);

/// A spec message about `source` without its "source:line:column: " (an override's node has
/// no place in the file).
std::string withoutLocation(const std::string& message, const std::string& source) {
  if (!message.starts_with(source + ":")) return message;
  std::size_t at = source.size() + 1;
  for (int part = 0; part < 2 && at < message.size() && std::isdigit(static_cast<unsigned char>(message[at])); ++part) {
    while (at < message.size() && std::isdigit(static_cast<unsigned char>(message[at]))) ++at;
    if (at < message.size() && message[at] == ':') ++at;
  }
  while (at < message.size() && message[at] == ' ') ++at;
  return message.substr(at);
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& overrides) {
  YAML::Node raw;
  try {
    raw = loadYamlDocument(text, source);
  } catch (const InvalidArgument& e) {
    throw spec::InputError(e.what());
  }
  if (!raw.IsDefined() || raw.IsNull()) {
    throw spec::InputError(source + ": the file is empty; expected a scenario (see `pilco schema`)");
  }
  if (overrides.empty()) return scenarioFromDocument(raw, source);
  // The file alone first, so that its own errors point into it.
  (void)scenarioFromDocument(raw, source);
  YAML::Node changed = YAML::Clone(raw);
  std::string applied;
  for (const std::string& overrideText : overrides) {
    const ScenarioOverride o = parseOverride(overrideText);
    applyOverride(changed, o);
    try {
      (void)spec::validate(changed, scenarioSpec(), source);
    } catch (const spec::InputError& e) {
      throw spec::InputError("--set " + o.text + ": " + withoutLocation(e.what(), source));
    }
    applied += (applied.empty() ? "" : ", ") + ("--set " + o.text);
  }
  Scenario sc;
  try {
    sc = scenarioFromDocument(changed, source);
  } catch (const spec::InputError& e) {
    throw spec::InputError(std::string(e.what()) + " (with " + applied + ")");
  }
  sc.overrides = overrides;
  return sc;
}

namespace {

Scenario scenarioFromDocument(const YAML::Node& raw, const std::string& source) {
  YAML::Node eff = spec::validate(raw, scenarioSpec(), source);
  const Checker check{source, raw};

  Scenario sc;
  sc.source = source;
  if (eff["name"]) {
    sc.name = eff["name"].Scalar();
  } else {
    // The file's stem, made a safe name: it becomes part of a folder name.
    sc.name = std::filesystem::path(source).stem().string();
    for (char& c : sc.name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
    }
    if (sc.name.size() > spec::kMaxNameLength) sc.name.resize(spec::kMaxNameLength);
    if (!spec::isSafeName(sc.name)) sc.name = "scenario" + sc.name;
    if (sc.name.size() > spec::kMaxNameLength) sc.name.resize(spec::kMaxNameLength);
    YAML::Node named(YAML::NodeType::Map);
    named["name"] = sc.name;
    for (const auto& entry : eff) named[entry.first.Scalar()] = entry.second;
    eff = named;
  }
  sc.seed = eff["seed"].as<std::uint64_t>();

  // Plant.
  const YAML::Node plant = eff["plant"];
  sc.plantType = plant["type"].Scalar();
  try {
    sc.dynamics = plants().find(sc.plantType).build(plant, NoContext{});
  } catch (const spec::InputError&) {
    throw;
  } catch (const ExpressionError& e) {
    // The character the expression parser stopped at: the scalar's place, plus its column
    // in the expression (and the opening quote of a quoted scalar).
    const YAML::Node scalar = raw["plant"]["parameters"]["derivatives"][e.index];
    YAML::Mark at = check.markOf({"plant", "parameters", "derivatives"}, e.index);
    at.column += static_cast<int>(e.column) + (scalar.IsDefined() && scalar.Tag() == "!" ? 1 : 0);
    throw spec::InputError(spec::location(source, at) + ": field 'plant.parameters.derivatives." +
                           std::to_string(e.index) + "': " + e.what());
  } catch (const InvalidArgument& e) {
    check.fail({"plant", "parameters"}, "plant.parameters", e.what());
  }
  sc.odeStates = sc.dynamics->stateNames();
  sc.augmentedStates = sc.dynamics->augmentedNames();
  sc.fullStates = sc.odeStates;
  sc.fullStates.insert(sc.fullStates.end(), sc.augmentedStates.begin(), sc.augmentedStates.end());
  const Index nu = sc.dynamics->controlDim();
  for (Index i = 0; i < nu; ++i) sc.controls.push_back(nu == 1 ? "u" : "u" + std::to_string(i + 1));
  // Variable names become column names of trajectory files and names in policy files.
  for (std::size_t k = 0; k < sc.fullStates.size(); ++k) {
    const std::string& name = sc.fullStates[k];
    const bool reserved = name == "step" || name == "time" || name == "cost" ||
                          name.rfind("latent.", 0) == 0 || name.rfind("sin(", 0) == 0 ||
                          name.rfind("cos(", 0) == 0 ||
                          std::find(sc.controls.begin(), sc.controls.end(), name) != sc.controls.end();
    if (!isValidColumnName(name) || reserved) {
      // Only plants that take their names from the file (linear_system) can get here.
      check.fail({"plant", "parameters", "state_names"},
                 "plant.parameters.state_names[" + std::to_string(k) + "]",
                 "the state name '" + name + "' is " + (reserved ? "reserved" : "not a valid name") +
                     " (names use " + std::string(kColumnNameCharacters) +
                     "; step, time, cost, the control names " + spec::joinNames(sc.controls) +
                     ", latent.* and sin(...)/cos(...) are taken)",
                 k);
    }
  }
  const Index nOde = sc.dynamics->stateDim();

  sc.simulator.dt = plant["sampling_time"].as<double>();
  const std::string hold = plant["control_hold"].Scalar();
  sc.simulator.hold = hold == "zoh" ? ControlHold::ZeroOrder
                      : hold == "foh" ? ControlHold::FirstOrder
                                      : ControlHold::Lag;
  sc.simulator.tau = plant["hold_time"] ? plant["hold_time"].as<double>() : sc.simulator.dt;
  if (!plant["hold_time"]) {
    // Its default is the sampling time: fill it in at its place, after control_hold.
    YAML::Node ordered(YAML::NodeType::Map);
    for (const auto& entry : plant) {
      ordered[entry.first.Scalar()] = entry.second;
      if (entry.first.Scalar() == "control_hold") ordered["hold_time"] = formatShortest(sc.simulator.tau);
    }
    eff["plant"] = ordered;
  }
  if (sc.simulator.hold == ControlHold::FirstOrder && sc.simulator.tau > sc.simulator.dt) {
    check.fail({"plant", "hold_time"}, "plant.hold_time",
               "the foh rise time must not exceed the sampling time " +
                   formatShortest(sc.simulator.dt));
  }
  sc.simulator.relTol = plant["ode_relative_tolerance"].as<double>();
  sc.simulator.absTol = plant["ode_absolute_tolerance"].as<double>();
  sc.noiseStd = spec::vectorOf(plant["measurement_noise_std"]);
  if (sc.noiseStd.size() != nOde) {
    check.fail({"plant", "measurement_noise_std"}, "plant.measurement_noise_std",
               "has " + std::to_string(sc.noiseStd.size()) + " entries, but the " + sc.plantType +
                   " plant has " + std::to_string(nOde) + " ODE states (" + spec::joinNames(sc.odeStates) + ")");
  }
  sc.constraints = readBounds(check, plant["constraints"], {"plant", "constraints"}, "plant.constraints",
                              sc.odeStates, "ODE state");

  // Indices.
  const YAML::Node idx = eff["indices"];
  sc.predicted = readNames(idx["state"]);
  if (sc.predicted.empty()) check.fail({"indices", "state"}, "indices.state", "must name at least one variable");
  for (const Index p : resolve(check, sc.predicted, sc.fullStates, "state", "the plant's variables")) {
    sc.predictedInFull.push_back(p);
  }
  sc.angles = readNames(idx["angles"]);
  std::vector<Index> angleIdx = resolve(check, sc.angles, sc.predicted, "angles", "indices.state");
  sc.augmentedPredicted = sc.predicted;
  for (const auto& a : sc.angles) {
    sc.augmentedPredicted.push_back("sin(" + a + ")");
    sc.augmentedPredicted.push_back("cos(" + a + ")");
  }
  sc.dynamicsInputs = readNames(idx["dynamics_inputs"]);
  sc.policyInputs = readNames(idx["policy_inputs"]);
  sc.differenceTargets = readNames(idx["difference_targets"]);
  const std::string augmentedName = "indices.state and the sin/cos of indices.angles";
  sc.layout.stateDim = static_cast<Index>(sc.predicted.size());
  sc.layout.angles = angleIdx;
  sc.layout.dynamicsInputs = resolve(check, sc.dynamicsInputs, sc.augmentedPredicted, "dynamics_inputs", augmentedName);
  sc.layout.policyInputs = resolve(check, sc.policyInputs, sc.augmentedPredicted, "policy_inputs", augmentedName);
  sc.layout.differenceTargets = resolve(check, sc.differenceTargets, sc.predicted, "difference_targets", "indices.state");
  if (sc.policyInputs.empty()) check.fail({"indices", "policy_inputs"}, "indices.policy_inputs", "must name at least one variable");

  // Start distribution.
  sc.startMean = spec::vectorOf(eff["start"]["mean"]);
  sc.startStd = spec::vectorOf(eff["start"]["std"]);
  for (const char* key : {"mean", "std"}) {
    const Index n = std::string(key) == "mean" ? sc.startMean.size() : sc.startStd.size();
    if (n != nOde) {
      check.fail({"start", key}, std::string("start.") + key,
                 "has " + std::to_string(n) + " entries, but the " + sc.plantType + " plant has " +
                     std::to_string(nOde) + " ODE states (" + spec::joinNames(sc.odeStates) + ")");
    }
  }

  for (std::size_t row = 0; row < eff["start"]["extra_means"].size(); ++row) {
    Vec mean = spec::vectorOf(eff["start"]["extra_means"][row]);
    if (mean.size() != nOde)
      check.fail({"start", "extra_means"}, "start.extra_means",
                 "has a row of " + std::to_string(mean.size()) + " entries, but the " + sc.plantType +
                     " plant has " + std::to_string(nOde) + " ODE states (" + spec::joinNames(sc.odeStates) + ")",
                 row);
    sc.extraStartMeans.push_back(std::move(mean));
  }

  // Components.
  sc.policyBlock = eff["policy"];
  sc.policyType = sc.policyBlock["type"].Scalar();
  sc.maxControl = spec::vectorOf(sc.policyBlock["max_control"]);
  if (sc.maxControl.size() != nu) {
    check.fail({"policy", "max_control"}, "policy.max_control",
               "has " + std::to_string(sc.maxControl.size()) + " entries, but the " + sc.plantType +
                   " plant has " + std::to_string(nu) + " control input" + (nu == 1 ? "" : "s"));
  }
  if (sc.policyBlock["initial_length_scales"] &&
      sc.policyBlock["initial_length_scales"].size() != sc.policyInputs.size()) {
    check.fail({"policy", "initial_length_scales"}, "policy.initial_length_scales",
               "has " + std::to_string(sc.policyBlock["initial_length_scales"].size()) +
                   " entries, expected " + std::to_string(sc.policyInputs.size()) +
                   " (one per policy input)");
  }
  sc.costBlock = eff["cost"];
  sc.costType = sc.costBlock["type"].Scalar();
  sc.cost.discount = sc.costBlock["discount"].as<double>();
  sc.cost.exploration = sc.costBlock["exploration"].as<double>();
  sc.dynmodelBlock = eff["dynmodel"];
  sc.dynmodelType = sc.dynmodelBlock["type"].Scalar();
  sc.dynamicsModel = dynamicsModels().find(sc.dynmodelType).build(sc.dynmodelBlock, NoContext{});

  // Learning.
  const YAML::Node learning = eff["learning"];
  sc.learning.horizon = learning["horizon"].as<Index>();
  sc.learning.randomRollouts = learning["random_rollouts"].as<Index>();
  sc.learning.randomActionScale = learning["random_action_scale"].as<double>();
  sc.learning.iterations = learning["iterations"].as<Index>();
  sc.learning.optimiser.maxIterations = learning["optimiser"]["max_iterations"].as<Index>();
  sc.learning.optimiser.maxEvaluations = learning["optimiser"]["max_evaluations"].as<Index>();
  sc.learning.optimiser.tolerance = learning["optimiser"]["tolerance"].as<double>();
  sc.learning.optimiser.memory = learning["optimiser"]["memory"].as<Index>();
  sc.learning.optimiser.gradientScaling =
      learning["optimiser"]["quasi_newton_scaling"].Scalar() == "gradient";
  sc.learning.optimiser.evaluationsPerIteration =
      learning["optimiser"]["evaluations_per_iteration"].as<Index>();
  sc.learning.optimiser.stallIterations = learning["optimiser"]["stall_iterations"].as<Index>();
  sc.learning.optimiser.stallTolerance = learning["optimiser"]["stall_tolerance"].as<double>();
  sc.learning.optimiser.maxSeconds = learning["optimiser"]["max_seconds"].as<double>();
  sc.learning.optimiser.freshStarts = learning["optimiser"]["fresh_starts"].as<Index>();
  sc.learning.optimiser.freshStartsUntilSolved = learning["optimiser"]["fresh_starts_until_solved"].as<bool>();
  sc.learning.optimiser.freshStartMargin = learning["optimiser"]["fresh_start_margin"].as<double>();
  sc.learning.optimiser.maxStep = learning["optimiser"]["max_step"].as<double>();
  sc.learning.optimiser.maxLengthScale = learning["optimiser"]["max_length_scale"].as<double>();
  sc.learning.optimiser.skipPredictedRejections =
      learning["optimiser"]["skip_predicted_rejections"].as<bool>();
  sc.learning.optimiser.restartWhenStuck = learning["optimiser"]["restart_when_stuck"].as<bool>();
  if (learning["parameter_bounds"]) {
    sc.learning.optimiser.parameterMin = learning["parameter_bounds"]["min"].as<double>();
    sc.learning.optimiser.parameterMax = learning["parameter_bounds"]["max"].as<double>();
    if (!(sc.learning.optimiser.parameterMin < sc.learning.optimiser.parameterMax))
      check.fail({"learning", "parameter_bounds", "max"}, "learning.parameter_bounds.max",
                 "must be greater than min");
  }
  const YAML::Node success = learning["success"];
  sc.learning.success.states = readBounds(check, success["states"], {"learning", "success", "states"},
                                          "learning.success.states", sc.fullStates, "variable");
  sc.learning.success.costBelow = success["cost_below"].as<double>();
  if (success["at_width"].as<double>() > 0) {
    // The saturating cost 1 - exp(-d^2 / (2 w'^2)) is below c exactly where d^2 is below
    // -2 w'^2 log(1 - c); there the cost at width w is 1 - (1 - c)^((w' / w)^2), and the average
    // over several widths is as monotone in d: the same set of states passes.
    const YAML::Node width = sc.costBlock["width"];
    if (!width)
      check.fail({"learning", "success", "at_width"}, "learning.success.at_width",
                 "needs a saturating cost with a width (cost.width); cost type '" + sc.costType +
                     "' has none");
    const std::vector<double> widths = costWidths(width);
    const double atWidth = success["at_width"].as<double>();
    const double below = sc.learning.success.costBelow;
    if (below < 1.0) {
      double converted = 0.0;
      for (const double w : widths) converted += 1.0 - std::pow(1.0 - below, (atWidth / w) * (atWidth / w));
      sc.learning.success.costBelow = converted / static_cast<double>(widths.size());
    }
  }
  sc.learning.success.overLast = success["over_last"].as<double>();
  sc.effective = eff;

  // The cost must fit the state it is given: build it once to check.
  try {
    (void)buildCost(sc);
  } catch (const InvalidArgument& e) {
    check.fail({"cost"}, "cost", e.what());
  }
  return sc;
}

}  // namespace

Scenario loadScenario(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  // Filesystem failures (missing, unreadable, a directory, too large) are IoErrors naming the path.
  return parseScenario(readFile(path, kMaxScenarioFileBytes), path.string(), overrides);
}

std::string effectiveYaml(const Scenario& scenario) {
  return "# effective scenario of " + scenario.source + " (every default filled in)\n" +
         spec::toYaml(scenario.effective);
}

std::unique_ptr<Cost> buildCost(const Scenario& sc) {
  CostContext context{sc.predicted, sc.angles};
  return costs().find(sc.costType).build(sc.costBlock, context);
}

std::unique_ptr<Policy> buildInitialPolicy(const Scenario& sc, Rng& rng) {
  // Distribution of the policy inputs at the start: the start distribution of the predicted
  // variables with their sin/cos (exact moments, as the original) when they are all ODE
  // states; otherwise estimated from samples of the start distribution.
  const Index d = static_cast<Index>(sc.predicted.size());
  const Index nOde = static_cast<Index>(sc.odeStates.size());
  Vec mean(d);
  Mat cov = Mat::Zero(d, d);
  const bool allOde = std::all_of(sc.predictedInFull.begin(), sc.predictedInFull.end(),
                                  [nOde](Index p) { return p < nOde; });
  Vec augMean;
  Mat augCov;
  if (allOde) {
    for (Index i = 0; i < d; ++i) {
      mean(i) = sc.startMean(sc.predictedInFull[static_cast<std::size_t>(i)]);
      cov(i, i) = std::pow(sc.startStd(sc.predictedInFull[static_cast<std::size_t>(i)]), 2);
    }
    const GaussianMap trig = trigAugment(mean, cov, sc.layout.angles);
    const Index a = trig.M.size();
    augMean.resize(d + a);
    augMean << mean, trig.M;
    augCov.resize(d + a, d + a);
    const Mat cross = cov * trig.C;
    augCov << cov, cross, cross.transpose(), trig.S;
  } else {
    Rng sampler(sc.seed ^ 0x5eedULL);
    const Index samples = 10000;
    Mat rows(samples, static_cast<Index>(sc.augmentedPredicted.size()));
    for (Index k = 0; k < samples; ++k) {
      Vec z = sc.startMean + sc.startStd.cwiseProduct(sampler.normalVector(nOde));
      Vec full(static_cast<Index>(sc.fullStates.size()));
      full << z, sc.dynamics->augment(z);
      Vec x(d);
      for (Index i = 0; i < d; ++i) x(i) = full(sc.predictedInFull[static_cast<std::size_t>(i)]);
      rows.row(k) = augmentPredicted(sc, x).transpose();
    }
    augMean = rows.colwise().mean().transpose();
    const Mat centred = rows.rowwise() - augMean.transpose();
    augCov = centred.transpose() * centred / static_cast<double>(samples - 1);
  }
  PolicyContext context;
  context.inputNames = sc.policyInputs;
  context.controlDim = sc.controlDim();
  context.rng = &rng;
  const auto& pi = sc.layout.policyInputs;
  context.inputMean.resize(static_cast<Index>(pi.size()));
  context.inputCovariance.resize(static_cast<Index>(pi.size()), static_cast<Index>(pi.size()));
  for (std::size_t i = 0; i < pi.size(); ++i) {
    context.inputMean(static_cast<Index>(i)) = augMean(pi[i]);
    for (std::size_t j = 0; j < pi.size(); ++j) {
      context.inputCovariance(static_cast<Index>(i), static_cast<Index>(j)) = augCov(pi[i], pi[j]);
    }
  }
  return policies().find(sc.policyType).build(sc.policyBlock, context);
}

Simulator buildSimulator(const Scenario& sc) { return Simulator(sc.dynamics, sc.simulator); }

RolloutSettings buildRolloutSettings(const Scenario& sc) {
  RolloutSettings settings;
  settings.horizon = sc.learning.horizon;
  settings.noiseCovariance = sc.noiseStd.array().square().matrix().asDiagonal();
  settings.constraints = sc.constraints;
  return settings;
}

StateCost buildStateCost(const Scenario& sc, std::shared_ptr<const Cost> cost) {
  std::vector<Index> select = sc.predictedInFull;
  return [cost = std::move(cost), select](const Vec& full) {
    Vec x(static_cast<Index>(select.size()));
    for (std::size_t i = 0; i < select.size(); ++i) x(static_cast<Index>(i)) = full(select[i]);
    return cost->pointCost(x);
  };
}

Vec augmentPredicted(const Scenario& sc, const Vec& predicted) {
  const Index d = predicted.size();
  Vec aug(static_cast<Index>(sc.augmentedPredicted.size()));
  aug.head(d) = predicted;
  for (std::size_t j = 0; j < sc.layout.angles.size(); ++j) {
    aug(d + 2 * static_cast<Index>(j)) = std::sin(predicted(sc.layout.angles[j]));
    aug(d + 2 * static_cast<Index>(j) + 1) = std::cos(predicted(sc.layout.angles[j]));
  }
  return aug;
}

Vec policyInput(const Scenario& sc, const Vec& fullState) {
  Vec x(static_cast<Index>(sc.predicted.size()));
  for (Index i = 0; i < x.size(); ++i) x(i) = fullState(sc.predictedInFull[static_cast<std::size_t>(i)]);
  const Vec aug = augmentPredicted(sc, x);
  Vec out(static_cast<Index>(sc.layout.policyInputs.size()));
  for (std::size_t i = 0; i < sc.layout.policyInputs.size(); ++i) {
    out(static_cast<Index>(i)) = aug(sc.layout.policyInputs[i]);
  }
  return out;
}

}  // namespace pilco
