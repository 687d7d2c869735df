// Every built-in component, registered explicitly: one function per family.
#include "pilco/scenario/registry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "pilco/core/check.hpp"
#include "pilco/cost/basic_costs.hpp"
#include "pilco/cost/composite_costs.hpp"
#include "pilco/cost/distance_cost.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/plant/cart_double_pendulum.hpp"
#include "pilco/plant/cart_pole.hpp"
#include "pilco/plant/double_pendulum.hpp"
#include "pilco/plant/expression_ode.hpp"
#include "pilco/plant/external_system.hpp"
#include "pilco/plant/linear_system.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/plant/pendulum.hpp"
#include "pilco/plant/unicycle.hpp"
#include "pilco/scenario/cost_geometry.hpp"

namespace pilco {

namespace {

using spec::Range;

constexpr Range kPositive{0.0, std::nullopt, true, false};
constexpr Range kNonNegative{0.0, std::nullopt, false, false};

Mat readMatrix(const YAML::Node& rows, const std::string& field) {
  const Index cols = rows.size() ? static_cast<Index>(rows[0].size()) : 0;
  Mat m(static_cast<Index>(rows.size()), cols);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (static_cast<Index>(rows[i].size()) != cols) {
      throw InvalidArgument(field + ": row " + std::to_string(i + 1) + " has " +
                            std::to_string(rows[i].size()) + " numbers, expected " +
                            std::to_string(cols) + " as the first row");
    }
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      m(static_cast<Index>(i), static_cast<Index>(j)) = rows[i][j].as<double>();
    }
  }
  return m;
}

// --- plants ----------------------------------------------------------------------------------

template <class Params>
Params readParameters(const YAML::Node& block, std::span<const PhysicalParameter<Params>> fields,
                      Params params) {
  const YAML::Node node = block["parameters"];
  for (const auto& f : fields) params.*(f.member) = node[f.name].template as<double>();
  return params;
}

Range rangeOf(ParameterBound bound) { return bound == ParameterBound::Positive ? kPositive : kNonNegative; }

/// The plant's own keys: its physical parameters (all with defaults, so optional).
template <class Params>
spec::NodePtr plantBlock(std::span<const PhysicalParameter<Params>> fields, const Params& defaults) {
  std::vector<spec::Property> props;
  for (const auto& f : fields) {
    props.push_back(spec::optional(f.name, spec::number(f.description, rangeOf(f.bound), defaults.*(f.member))));
  }
  return spec::object("", {spec::optional("parameters",
                                          spec::defaultedObject("physical parameters (defaults: "
                                                                "the original package's values)",
                                                                std::move(props)))});
}

/// A plant type declared in its own files (PhysicalPlantType), as a registry entry.
template <class Params>
void addPhysicalPlant(PlantRegistry& r, const PhysicalPlantType<Params>& type) {
  spec::NodePtr block = plantBlock(type.parameters, Params{});
  if (type.variant.key != nullptr) {
    auto withVariant = std::make_shared<spec::Node>(*block);
    withVariant->properties.push_back(spec::optional(
        type.variant.key, spec::string(type.variant.description, type.variant.values, type.variant.values.front())));
    block = withVariant;
  }
  r.add({type.name, type.description, block,
         [type](const YAML::Node& b, const NoContext&) -> std::shared_ptr<const Dynamics> {
           std::string variant;
           if (type.variant.key != nullptr) {
             const YAML::Node chosen = b[type.variant.key];
             variant = chosen ? chosen.Scalar() : type.variant.values.front();
           }
           return type.build(readParameters(b, type.parameters, Params{}), variant);
         }});
}

void registerPlants(PlantRegistry& r) {
  addPhysicalPlant(r, pendulumType());
  addPhysicalPlant(r, cartPoleType());
  addPhysicalPlant(r, pendubotType());
  addPhysicalPlant(r, doublePendulumType());
  addPhysicalPlant(r, cartDoublePendulumType());
  addPhysicalPlant(r, unicycleType());
}

void registerLinearSystem(PlantRegistry& r) {
  const auto names = spec::array("names of the states, in order", spec::string("a variable name"), 1);
  r.add({"linear_system",
         "linear time-invariant system dz/dt = A z + B u with named states, described entirely "
         "in the scenario file (for a new system that is linear)",
         spec::object("", {spec::required(
                              "parameters",
                              spec::object("the system",
                                           {spec::required("state_names", names),
                                            spec::required("A", spec::matrix("n x n state matrix, one row per state")),
                                            spec::required("B", spec::matrix("n x m input matrix, one row per state, one column per control"))}))}),
         [](const YAML::Node& b, const NoContext&) -> std::shared_ptr<const Dynamics> {
           const YAML::Node p = b["parameters"];
           std::vector<std::string> stateNames;
           for (const auto& n : p["state_names"]) stateNames.push_back(n.Scalar());
           return std::make_shared<LinearSystem>(std::move(stateNames), readMatrix(p["A"], "A"),
                                                 readMatrix(p["B"], "B"));
         }});
}

/// The variables of a plant whose file names them (ode, external): their properties and values.
std::vector<spec::Property> declaredVariables(const std::string& states) {
  return {spec::required("state_names", spec::array(states, spec::string("a variable name"), 1)),
          spec::optional("controls", spec::integer("number of controls (named u, or u1..um)", {1, 64}, 1)),
          spec::optional("angles", spec::array("states that are angles", spec::string("a state name")))};
}

struct DeclaredVariables {
  std::vector<std::string> states, angles;
  Index controls = 1;
};

DeclaredVariables readDeclaredVariables(const YAML::Node& parameters) {
  DeclaredVariables v;
  for (const auto& n : parameters["state_names"]) v.states.push_back(n.Scalar());
  if (parameters["angles"])
    for (const auto& n : parameters["angles"]) v.angles.push_back(n.Scalar());
  if (parameters["controls"]) v.controls = parameters["controls"].as<Index>();
  return v;
}

void registerExpressionOde(PlantRegistry& r) {
  const auto constant = spec::object("a named constant",
                                     {spec::required("name", spec::string("its name in the expressions")),
                                      spec::required("value", spec::number("its value"))});
  r.add({"ode",
         "a nonlinear system of your own: dz/dt as one expression per state (muParser syntax: the "
         "states, the controls u or u1..um, the constants; sin, cos, exp, sqrt, ^ ...), parsed once",
         spec::object(
             "",
             {spec::required(
                 "parameters",
                 spec::object("the system",
                              [&] {
                                auto properties = declaredVariables("names of the states, in order");
                                properties.push_back(spec::optional("constants", spec::array("named constants", constant)));
                                properties.push_back(spec::required(
                                    "derivatives", spec::array("d/dt of each state, in state_names order",
                                                               spec::string("an expression"), 1)));
                                return properties;
                              }()))}),
         [](const YAML::Node& b, const NoContext&) -> std::shared_ptr<const Dynamics> {
           const YAML::Node p = b["parameters"];
           DeclaredVariables v = readDeclaredVariables(p);
           std::vector<OdeConstant> constants;
           if (p["constants"])
             for (const auto& c : p["constants"]) constants.push_back({c["name"].Scalar(), c["value"].as<double>()});
           std::vector<std::string> derivatives;
           for (const auto& d : p["derivatives"]) derivatives.push_back(d.Scalar());
           // An expression that does not parse is an ExpressionError, which the loader places
           // in the file.
           return std::make_shared<ExpressionOde>(std::move(v.states), v.controls, std::move(v.angles),
                                                  std::move(constants), derivatives);
         }});
}

void registerExternalSystem(PlantRegistry& r) {
  r.add({"external",
         "a system without equations of motion (a real robot): its trials come from the system, "
         "through `command` or recorded by hand (see the README, \"Real robots\")",
         spec::object(
             "",
             {spec::required(
                 "parameters",
                 spec::object("the system",
                              [] {
                                auto properties = declaredVariables("names of the measured states, in order");
                                properties.push_back(spec::optional(
                                    "command", spec::string("shell command that applies a policy and records its trial: "
                                                            "{policy} {actions} {out} {trial} {horizon} {dt} are "
                                                            "replaced; empty: wait for the recorded file")));
                                return properties;
                              }()))}),
         [](const YAML::Node& b, const NoContext&) -> std::shared_ptr<const Dynamics> {
           const YAML::Node p = b["parameters"];
           DeclaredVariables v = readDeclaredVariables(p);
           return std::make_shared<ExternalSystem>(std::move(v.states), v.controls, v.angles,
                                                   p["command"] ? p["command"].Scalar() : std::string());
         }});
}

// --- policies --------------------------------------------------------------------------------


/// Samples from N(mean, cov) (cov positive semi-definite) n times, one sample per row.
Mat sampleRows(const Vec& mean, const Mat& cov, Index n, Rng& rng) {
  const Eigen::SelfAdjointEigenSolver<Mat> eig(cov);
  const Mat root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  Mat out(n, mean.size());
  for (Index i = 0; i < n; ++i) out.row(i) = (mean + root * rng.normalVector(mean.size())).transpose();
  return out;
}

bool isTrigName(const std::string& name) {
  return name.rfind("sin(", 0) == 0 || name.rfind("cos(", 0) == 0;
}

std::unique_ptr<Policy> squashed(std::unique_ptr<Policy> inner, const YAML::Node& block,
                                 const PolicyContext& c) {
  const Vec maxU = spec::vectorOf(block["max_control"]);
  if (maxU.size() != c.controlDim) {
    throw InvalidArgument("policy.max_control has " + std::to_string(maxU.size()) +
                          " entries, but the plant has " + std::to_string(c.controlDim) +
                          " control inputs");
  }
  if (!block["squash"].as<bool>()) return inner;
  return std::make_unique<SquashedPolicy>(std::move(inner), maxU);
}

std::vector<spec::Property> commonPolicyKeys() {
  return {spec::required("max_control",
                         spec::numbers("the control limits u_max, one per control input: random "
                                       "actions are uniform in [-u_max, u_max] and the policy "
                                       "output is squashed into that range",
                                       kPositive, 1)),
          spec::optional("squash", spec::boolean("squash the policy output into [-u_max, u_max] "
                                                 "with the saturation sin(x)(9 + ... )/8 (gSat)",
                                                 true))};
}

using Rule = PolicyFileExtent::Rule;

void registerPolicies(PolicyRegistry& r) {
  {
    std::vector<spec::Property> keys{
        spec::optional("basis_functions",
                       spec::integer("number of Gaussian basis functions (the original's nc)",
                                     Range{1.0, limits::kMaxBasisFunctions}, 10)),
        spec::optional("initial_length_scales",
                       spec::numbers("initial length-scales, one per policy input (default: 1 for "
                                     "plain variables, 0.7 for sin/cos ones, as the original)",
                                     kPositive, 1)),
        spec::optional("initial_target_std",
                       spec::number("standard deviation of the random initial targets",
                                    kNonNegative, 0.1))};
    for (auto& k : commonPolicyKeys()) keys.push_back(k);
    r.add({"rbf",
           "radial-basis-function network (the mean of a GP with a learned pseudo training set, "
           "the original's congp), squashed; centres start at samples of the start distribution",
           spec::object("", std::move(keys)),
           [](const YAML::Node& b, const PolicyContext& c) -> std::unique_ptr<Policy> {
             const Index n = b["basis_functions"].as<Index>();
             const Index d = static_cast<Index>(c.inputNames.size());
             const Index e = c.controlDim;
             Vec ell(d);
             if (b["initial_length_scales"]) {
               ell = spec::vectorOf(b["initial_length_scales"]);
               if (ell.size() != d) {
                 throw InvalidArgument("policy.initial_length_scales has " +
                                       std::to_string(ell.size()) + " entries, expected " +
                                       std::to_string(d) + " (one per policy input)");
               }
             } else {
               for (Index i = 0; i < d; ++i) ell(i) = isTrigName(c.inputNames[i]) ? 0.7 : 1.0;
             }
             Mat centres = sampleRows(c.inputMean, c.inputCovariance, n, *c.rng);
             const double targetStd = b["initial_target_std"].as<double>();
             Mat targets = targetStd * c.rng->normalMatrix(n, e);
             Mat hyp(d + 2, e);
             for (Index a = 0; a < e; ++a) {
               hyp.col(a).head(d) = ell.array().log().matrix();
               hyp(d, a) = 0.0;
               hyp(d + 1, a) = std::log(0.01);
             }
             return squashed(std::make_unique<RbfPolicy>(std::move(centres), std::move(targets),
                                                         std::move(hyp)),
                             b, c);
           },
           PolicyFileFormat{
               .layout = {.type = "rbf",
                          .fields = {{.key = "centres",
                                      .description = "n rows of D numbers, one per basis function",
                                      .rows = {.reason = "one per basis function"},
                                      .columns = {.rule = Rule::Inputs, .reason = "one per input"}},
                                     {.key = "targets",
                                      .description = "n rows of E numbers",
                                      .rows = {.rule = Rule::RowsOf, .key = "centres", .reason = "one per row of 'centres'"},
                                      .columns = {.reason = "one per control output"}},
                                     {.key = "log_hyper",
                                      .description = "D + 2 rows of E numbers: the log length-scales, log signal "
                                                     "std and log noise std, one column per output",
                                      .rows = {.rule = Rule::Inputs,
                                               .offset = 2,
                                               .reason = "{D} log length-scales, the log signal std and the log "
                                                         "noise std"},
                                      .columns = {.rule = Rule::ColumnsOf, .key = "targets",
                                                  .reason = "one per column of 'targets'"}}},
                          .controlsKey = "targets",
                          .controlsInColumns = true},
               .read = [](const PolicyFileData& d) -> std::unique_ptr<Policy> {
                 return std::make_unique<RbfPolicy>(d.parameter("centres"), d.parameter("targets"),
                                                    d.parameter("log_hyper"));
               },
               .write = [](const Policy& inner, PolicyFileData& d) {
                 const auto* rbf = dynamic_cast<const RbfPolicy*>(&inner);
                 if (rbf == nullptr) return false;
                 d.parameters = {{"centres", rbf->centres()}, {"targets", rbf->targets()}, {"log_hyper", rbf->hyp()}};
                 return true;
               }}});
  }
  {
    std::vector<spec::Property> keys{
        spec::optional("initial_weight_std",
                       spec::number("standard deviation of the random initial weights (the bias "
                                    "starts at zero)",
                                    kNonNegative, 0.01))};
    for (auto& k : commonPolicyKeys()) keys.push_back(k);
    r.add({"linear",
           "affine policy u = W x + b (the original's conlin), squashed",
           spec::object("", std::move(keys)),
           [](const YAML::Node& b, const PolicyContext& c) -> std::unique_ptr<Policy> {
             const Index d = static_cast<Index>(c.inputNames.size());
             Mat w = b["initial_weight_std"].as<double>() * c.rng->normalMatrix(c.controlDim, d);
             return squashed(std::make_unique<LinearPolicy>(std::move(w), Vec::Zero(c.controlDim)),
                             b, c);
           },
           PolicyFileFormat{
               .layout = {.type = "linear",
                          .fields = {{.key = "weights",
                                      .description = "E rows of D numbers",
                                      .rows = {.reason = "one per control output"},
                                      .columns = {.rule = Rule::Inputs, .reason = "one per input"}},
                                     {.key = "bias",
                                      .description = "E numbers",
                                      .numbers = true,
                                      .rows = {.rule = Rule::RowsOf, .key = "weights", .reason = "one per row of 'weights'"}}},
                          .controlsKey = "weights"},
               .read = [](const PolicyFileData& d) -> std::unique_ptr<Policy> {
                 return std::make_unique<LinearPolicy>(d.parameter("weights"), d.parameter("bias").col(0));
               },
               .write = [](const Policy& inner, PolicyFileData& d) {
                 const auto* linear = dynamic_cast<const LinearPolicy*>(&inner);
                 if (linear == nullptr) return false;
                 d.parameters = {{"weights", linear->weights()}, {"bias", Mat(linear->bias())}};
                 return true;
               }}});
  }
}

// --- costs -----------------------------------------------------------------------------------


spec::NodePtr distanceBlock(std::vector<spec::Property> keys, double defaultWidth) {
  auto width = std::make_shared<spec::Node>(*spec::oneOf(
      "width sigma_c of the saturating cost 1 - exp(-d^2 / (2 sigma_c^2)) [m], or several, whose "
      "costs are averaged (the original's cost.width vector)",
      {spec::number("one width", kPositive), spec::numbers("widths, averaged", kPositive, 1)}));
  width->defaultValue = YAML::Node(formatShortest(defaultWidth));
  keys.push_back(spec::optional("width", width));
  return spec::object("", std::move(keys));
}

void registerCosts(CostRegistry& r) {
  r.add({"pendulum_distance",
         "saturating cost of the distance of the pendulum tip to its upright position (the "
         "original's loss_pendulum); needs dtheta, theta (an angle)",
         distanceBlock({spec::optional("length", spec::number("pendulum length [m]", kPositive, 1.0))}, 0.5),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           return pendulumDistanceCost(c, b["length"].as<double>(), costWidths(b["width"]),
                                       b["exploration"].as<double>());
         }});
  r.add({"cart_pole_distance",
         "saturating cost of the distance of the pole tip to its upright position above the "
         "track's centre (the original's loss_cp); needs x, theta (an angle)",
         distanceBlock({spec::optional("pole_length", spec::number("pole length [m]", kPositive, 0.5))}, 0.25),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           return cartPoleDistanceCost(c, b["pole_length"].as<double>(), costWidths(b["width"]),
                                       b["exploration"].as<double>());
         }});
  const auto links = [](double l1, double l2) {
    YAML::Node def(YAML::NodeType::Sequence);
    def.push_back(formatShortest(l1));
    def.push_back(formatShortest(l2));
    return spec::array("link lengths [m], inner then outer", spec::number("", kPositive), 2, 2, def);
  };
  r.add({"double_pendulum_distance",
         "saturating cost of the distance of the outer tip of a double pendulum to its upright "
         "position (the original's loss_pendubot and loss_dp); needs theta1, theta2 (angles)",
         distanceBlock({spec::optional("link_lengths", links(0.5, 0.5))}, 0.5),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           return doublePendulumDistanceCost(c, b["link_lengths"][0].as<double>(),
                                             b["link_lengths"][1].as<double>(),
                                             costWidths(b["width"]), b["exploration"].as<double>());
         }});
  r.add({"cart_double_pendulum_distance",
         "saturating cost of the distance of the outer tip of the cart's double pendulum to its "
         "upright position above the track's centre (the original's loss_cdp); needs x, theta1, "
         "theta2 (angles)",
         distanceBlock({spec::optional("link_lengths", links(1.0, 1.0))}, 0.5),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           return cartDoublePendulumDistanceCost(c, b["link_lengths"][0].as<double>(),
                                                 b["link_lengths"][1].as<double>(),
                                                 costWidths(b["width"]),
                                                 b["exploration"].as<double>());
         }});
  r.add({"unicycle_distance",
         "saturating cost of the unicycle's distance from upright at the origin (the original's "
         "loss_unicycle); needs its predicted state",
         distanceBlock({spec::optional("wheel_radius", spec::number("wheel radius [m]", kPositive, 0.22)),
                        spec::optional("rod_length", spec::number("length of the rod to the top [m]", kPositive, 0.81))},
                       1.0),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           return unicycleDistanceCost(c, b["wheel_radius"].as<double>(), b["rod_length"].as<double>(),
                                       costWidths(b["width"]), b["exploration"].as<double>());
         }});
  r.add({"saturating",
         "saturating cost 1 - exp(-(j - t)' Q (j - t) / (2 sigma_c^2)) of the state j augmented "
         "with sin and cos of its angles (the original's lossSat with the scenario geometry as "
         "Q); for a new system",
         distanceBlock({spec::required("target", spec::numbers("target state, one value per "
                                                               "indices.state variable", {}, 1)),
                        spec::required("weights", spec::matrix("Q, symmetric positive semi-definite, "
                                                               "over [state; sin and cos of each "
                                                               "angle, in indices.angles order]"))},
                       1.0),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           const Vec target = spec::vectorOf(b["target"]);
           const Mat q = readMatrix(b["weights"], "cost.weights");
           return saturatingStateCost(c, target, q, costWidths(b["width"]),
                                      b["exploration"].as<double>());
         }});
}

/// The cost with the block's UCB exploration term (none for kappa = 0).
std::unique_ptr<Cost> explored(std::unique_ptr<Cost> cost, const YAML::Node& block) {
  // The terms of a sum have no exploration of their own: the sum's block has it.
  const double kappa = block["exploration"] ? block["exploration"].as<double>() : 0.0;
  if (kappa == 0.0) return cost;
  return std::make_unique<ExploringCost>(std::shared_ptr<const Cost>(std::move(cost)), kappa);
}

/// A vector or matrix of the cost block sized for the scenario's predicted state.
void requireStateSize(Index got, Index expected, const std::string& what) {
  if (got != expected)
    throw InvalidArgument(what + " has " + std::to_string(got) + " entries, expected " +
                          std::to_string(expected) + " (one per indices.state variable)");
}

void registerBasicCosts(CostRegistry& r) {
  r.add({"quadratic",
         "quadratic cost (x - t)' W (x - t) of the predicted state x (the original's lossQuad); "
         "unbounded, for regulation near a target",
         spec::object("", {spec::required("target", spec::numbers("target state t, one value per "
                                                                  "indices.state variable", {}, 1)),
                           spec::required("weights", spec::matrix("W, one row and one column per "
                                                                  "indices.state variable (only its "
                                                                  "symmetric part matters)"))}),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           const auto d = static_cast<Index>(c.stateNames.size());
           const Vec target = spec::vectorOf(b["target"]);
           const Mat w = readMatrix(b["weights"], "cost.weights");
           requireStateSize(target.size(), d, "cost.target");
           requireStateSize(w.rows(), d, "cost.weights (rows)");
           requireStateSize(w.cols(), d, "cost.weights (columns)");
           return explored(std::make_unique<QuadraticCost>(w, target), b);
         }});
  r.add({"linear",
         "linear cost a' (x - b) of the predicted state x (the original's lossLin)",
         spec::object("", {spec::required("slope", spec::numbers("a, one value per indices.state "
                                                                 "variable", {}, 1)),
                           spec::required("offset", spec::numbers("b, one value per indices.state "
                                                                  "variable", {}, 1))}),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           const auto d = static_cast<Index>(c.stateNames.size());
           const Vec a = spec::vectorOf(b["slope"]);
           const Vec offset = spec::vectorOf(b["offset"]);
           requireStateSize(a.size(), d, "cost.slope");
           requireStateSize(offset.size(), d, "cost.offset");
           return explored(std::make_unique<LinearCost>(a, offset), b);
         }});
  r.add({"hinge",
         "hinge cost a (max(0, x - upper) + max(0, lower - x)) of one predicted variable x (the "
         "original's lossHinge): zero between the corners, linear outside; a corner left out is "
         "absent (a one-sided hinge)",
         spec::object("", {spec::required("state", spec::string("the variable, one of indices.state")),
                           spec::optional("lower", spec::number("lower corner")),
                           spec::optional("upper", spec::number("upper corner")),
                           spec::optional("slope", spec::number("slope a", kPositive, 1.0))}),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           const std::string name = b["state"].Scalar();
           const auto found = std::find(c.stateNames.begin(), c.stateNames.end(), name);
           if (found == c.stateNames.end())
             throw InvalidArgument("cost.state: '" + name + "' is not a predicted variable (indices.state: " +
                                   spec::joinNames(c.stateNames) + ")");
           constexpr double inf = std::numeric_limits<double>::infinity();
           const double lower = b["lower"] ? b["lower"].as<double>() : -inf;
           const double upper = b["upper"] ? b["upper"].as<double>() : inf;
           if (!(lower <= upper))
             throw InvalidArgument("cost.lower (" + formatShortest(lower) + ") is above cost.upper (" +
                                   formatShortest(upper) + ")");
           auto hinge = std::make_shared<HingeCost>(b["slope"].as<double>(), lower, upper);
           const std::vector<Index> at{static_cast<Index>(found - c.stateNames.begin())};
           return explored(std::make_unique<SelectedCost>(hinge, at, static_cast<Index>(c.stateNames.size())), b);
         }});

  // The costs a sum can add: those that provide s^-1 cov(x, c), which the cross terms need.
  std::vector<std::pair<std::string, spec::NodePtr>> terms;
  for (const auto& e : r.entries()) {
    if (e.type != "quadratic" && e.type != "linear" && e.type != "hinge") continue;
    auto described = std::make_shared<spec::Node>(*e.block);
    described->description = e.description;
    terms.emplace_back(e.type, described);
  }
  r.add({"sum",
         "sum of quadratic, linear and hinge costs of the predicted state (the original's "
         "lossAdd), e.g. a target plus a penalty near a limit; the variance adds the parts' "
         "covariances, linearised",
         spec::object("", {spec::required("terms", spec::array("the costs to add, each a block with its "
                                                               "own type and parameters",
                                                               spec::choice("a cost to add", std::move(terms)), 1))}),
         [](const YAML::Node& b, const CostContext& c) -> std::unique_ptr<Cost> {
           std::vector<std::shared_ptr<const Cost>> parts;
           for (const YAML::Node& term : b["terms"]) parts.push_back(costs().find(term["type"].Scalar()).build(term, c));
           return explored(std::make_unique<SumCost>(std::move(parts)), b);
         }});
}

// --- dynamics models -------------------------------------------------------------------------

void registerDynamicsModels(DynamicsModelRegistry& r) {
  r.add({"gp",
         "Gaussian process per predicted variable, SE-ARD kernel, trained by penalised evidence "
         "maximisation; FITC sparse approximation once the data outgrow the inducing inputs",
         spec::object(
             "",
             {spec::optional("inducing_points",
                             spec::integer("number of FITC inducing inputs; the full GP is used "
                                           "while the training set is at most this large",
                                           Range{1.0, limits::kMaxInducingPoints}, 300)),
              spec::optional("shared_inducing",
                             spec::boolean("one set of inducing inputs shared by all outputs "
                                           "(false: one set per output)",
                                           true)),
              spec::optional("full_iterations",
                             spec::integer("maximum optimiser iterations when training the full GP",
                                           Range{1.0, limits::kMaxTrainingIterations}, 300)),
              spec::optional("full_stall_iterations",
                             spec::integer("stop training a full GP output once its objective "
                                           "improved by less than full_stall_tolerance of itself "
                                           "over this many iterations (0: never)",
                                           Range{0.0, limits::kMaxTrainingIterations}, 10)),
              spec::optional("full_stall_tolerance",
                             spec::number("relative improvement of a full GP output's objective "
                                          "over full_stall_iterations below which its training stops",
                                          Range{0.0, std::nullopt}, 1e-6)),
              spec::optional("full_line_search_evaluations",
                             spec::integer("evaluations allowed in one line search of a full GP "
                                           "output's training; one that needs more ends it (0: no "
                                           "limit; 20: the original's minimize)",
                                           Range{0.0, limits::kMaxEvaluationsPerIteration}, 20)),
              spec::optional("sparse_iterations",
                             spec::integer("maximum optimiser iterations when training the sparse GP",
                                           Range{1.0, limits::kMaxTrainingIterations}, 500)),
              spec::optional("sparse_stall_iterations",
                             spec::integer("stop the inducing inputs' training once the FITC "
                                           "objective improved by less than sparse_stall_tolerance "
                                           "of itself over this many iterations (0: never)",
                                           Range{0.0, limits::kMaxTrainingIterations}, 20)),
              spec::optional("sparse_stall_tolerance",
                             spec::number("relative improvement of the FITC objective over "
                                          "sparse_stall_iterations below which the inducing inputs' "
                                          "training stops",
                                          Range{0.0, std::nullopt}, 1e-4)),
              spec::optional("sparse_memory",
                             spec::integer("quasi-Newton pairs kept by the inducing inputs' training",
                                           Range{1.0, 1000.0}, 10)),
              spec::optional("sparse_scaling",
                             spec::string("the inducing inputs' quasi-Newton scaling: gradient "
                                          "(y'y/s'y) or step (s'y/s's, Ipopt's scalar1)",
                                          {"gradient", "step"}, "gradient")),
              spec::optional("sparse_skip_predicted_rejections",
                             spec::boolean("refuse, without evaluating the FITC objective, the "
                                           "inducing inputs' line-search trial points that the "
                                           "quadratic through the objective and its slope at the "
                                           "iterate and its value at the last rejected trial "
                                           "point predicts to rise (as the policy search's "
                                           "skip_predicted_rejections)",
                                           false)),
              spec::optional("sparse_objective",
                             spec::string("what the inducing inputs are trained to: fitc, the "
                                          "FITC evidence (the original's), or vfe, the variational "
                                          "bound, whose inducing inputs cover the data rather than "
                                          "explain what they miss as noise; the model predicts "
                                          "with FITC's equations either way",
                                          {"fitc", "vfe"}, "fitc")),
              spec::optional("signal_to_noise",
                             spec::number("signal-to-noise ratio above which the hyper-parameter "
                                          "penalty sets in (hypCurb's snr)",
                                          kPositive, 1000.0)),
              spec::optional("length_scale_ratio",
                             spec::number("length-scale to data-spread ratio above which the "
                                          "penalty sets in (hypCurb's ls)",
                                          kPositive, 100.0))}),
         [](const YAML::Node& b, const NoContext&) {
           DynamicsModelSettings s;
           s.inducingPoints = b["inducing_points"].as<Index>();
           s.sharedInducing = b["shared_inducing"].as<bool>();
           s.fullIterations = b["full_iterations"].as<Index>();
           s.fullStallIterations = b["full_stall_iterations"].as<Index>();
           s.fullStallTolerance = b["full_stall_tolerance"].as<double>();
           s.fullLineSearchEvaluations = b["full_line_search_evaluations"].as<Index>();
           s.sparseIterations = b["sparse_iterations"].as<Index>();
           s.sparseStallIterations = b["sparse_stall_iterations"].as<Index>();
           s.sparseStallTolerance = b["sparse_stall_tolerance"].as<double>();
           s.sparseMemory = b["sparse_memory"].as<Index>();
           s.sparseStepScaling = b["sparse_scaling"].Scalar() == "step";
           s.sparseSkipPredictedRejections = b["sparse_skip_predicted_rejections"].as<bool>();
           s.sparseObjective = b["sparse_objective"].Scalar() == inducingObjectiveKey(InducingObjective::Variational)
                                   ? InducingObjective::Variational
                                   : InducingObjective::Fitc;
           s.signalToNoise = b["signal_to_noise"].as<double>();
           s.lengthScaleRatio = b["length_scale_ratio"].as<double>();
           return s;
         }});
}

}  // namespace

std::vector<spec::Property> commonCostKeys() {
  return {spec::optional("exploration",
                         spec::number("UCB exploration weight kappa: the cost is E[c] + kappa "
                                      "sqrt(V[c]); negative values explore (the original's expl)",
                                      {}, 0.0)),
          spec::optional("discount",
                         spec::number("discount factor gamma of the summed costs",
                                      Range{0.0, 1.0, true, false}, 1.0))};
}

const PlantRegistry& plants() {
  static const PlantRegistry registry = [] {
    PlantRegistry r("plant");
    registerPlants(r);
    registerLinearSystem(r);
    registerExpressionOde(r);
    registerExternalSystem(r);
    return r;
  }();
  return registry;
}

const PolicyRegistry& policies() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r("policy");
    registerPolicies(r);
    return r;
  }();
  return registry;
}

PolicyFileLayouts policyFileLayouts() {
  static const std::vector<PolicyFileLayout> layouts = [] {
    std::vector<PolicyFileLayout> all;
    for (const auto& e : policies().entries()) all.push_back(e.extra.layout);
    return all;
  }();
  return layouts;
}

const CostRegistry& costs() {
  static const CostRegistry registry = [] {
    CostRegistry r("cost");
    registerCosts(r);
    registerBasicCosts(r);
    return r;
  }();
  return registry;
}

const DynamicsModelRegistry& dynamicsModels() {
  static const DynamicsModelRegistry registry = [] {
    DynamicsModelRegistry r("dynamics model");
    registerDynamicsModels(r);
    return r;
  }();
  return registry;
}

std::vector<double> costWidths(const YAML::Node& width) {
  std::vector<double> out;
  if (width.IsSequence()) {
    for (const auto& w : width) out.push_back(spec::numberOf(w));
  } else {
    out.push_back(spec::numberOf(width));
  }
  return out;
}

}  // namespace pilco
