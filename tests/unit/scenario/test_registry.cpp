// The component registries, and the plants and costs the scenario files build: reference
// vectors of the original dynamics_*.m and loss_*.m, and costs placed into other state orders.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/cost/distance_cost.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/plant/cart_double_pendulum.hpp"
#include "pilco/plant/cart_pole.hpp"
#include "pilco/plant/double_pendulum.hpp"
#include "pilco/plant/pendulum.hpp"
#include "pilco/plant/unicycle.hpp"
#include "pilco/scenario/cost_geometry.hpp"
#include "pilco/scenario/registry.hpp"
#include "pilco/scenario/scenario.hpp"
#include "scenario_testing.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

// Closed-form functions a few steps from the reference: rounding only.
constexpr double kRefRel = 1e-10;
constexpr double kRefAbs = 1e-12;

template <class Registry>
std::vector<std::string> typesOf(const Registry& registry) {
  std::vector<std::string> types;
  for (const auto& e : registry.entries()) types.push_back(e.type);
  return types;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// The plant an entry builds from an empty block (every parameter at its default).
std::shared_ptr<const Dynamics> defaultPlant(const PlantRegistry::Entry& entry) {
  const YAML::Node filled = spec::validate(YAML::Node(YAML::NodeType::Map), *entry.block, "(defaults)");
  return entry.build(filled, NoContext{});
}

struct DocumentedPlant {
  std::string type;
  std::vector<std::string> states;
  Index controls;
  std::vector<std::string> augmented;
  std::shared_ptr<const Dynamics> reference;  ///< default-constructed
};

std::vector<DocumentedPlant> documentedPlants() {
  return {{"pendulum", {"dtheta", "theta"}, 1, {}, std::make_shared<Pendulum>()},
          {"cart_pole", {"x", "v", "dtheta", "theta"}, 1, {}, std::make_shared<CartPole>()},
          {"pendubot", {"dtheta1", "dtheta2", "theta1", "theta2"}, 1, {},
           std::make_shared<DoublePendulum>(DoublePendulumParams{}, 1)},
          {"double_pendulum", {"dtheta1", "dtheta2", "theta1", "theta2"}, 2, {},
           std::make_shared<DoublePendulum>(DoublePendulumParams{}, 2)},
          {"cart_double_pendulum", {"x", "v", "dtheta1", "dtheta2", "theta1", "theta2"}, 1, {},
           std::make_shared<CartDoublePendulum>()},
          {"unicycle",
           {"dtheta", "dphi", "dpsiw", "dpsif", "dpsit", "x", "y", "theta", "phi", "psiw", "psif", "psit"},
           2,
           {"dx", "dy", "dxc", "dyc", "xc", "yc"},
           std::make_shared<Unicycle>()}};
}

/// A scenario file's text with one piece replaced (which must be there).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not in the text");
  return text.replace(at, from.size(), to);
}

/// The lengths a cost block gives (the original's cost.p).
std::vector<double> costLengths(const Scenario& sc) {
  const YAML::Node b = sc.costBlock;
  if (sc.costType == "pendulum_distance") return {b["length"].as<double>()};
  if (sc.costType == "cart_pole_distance") return {b["pole_length"].as<double>()};
  if (sc.costType == "unicycle_distance") return {b["wheel_radius"].as<double>(), b["rod_length"].as<double>()};
  return {b["link_lengths"][0].as<double>(), b["link_lengths"][1].as<double>()};
}

// The full state of the original settings_unicycle.m (1-based there); dyno selects from it.
const std::vector<std::string> kOriginalUnicycleState{
    "dx", "dy", "dxc", "dyc", "dtheta", "dphi", "dpsiw", "dpsif", "dpsit",
    "x",  "y",  "xc",  "yc",  "theta",  "phi",  "psiw",  "psif",  "psit"};

}  // namespace

TEST_CASE("the registries list the built-in components", "[scenario][registry]") {
  CHECK(typesOf(plants()) == std::vector<std::string>{"pendulum", "cart_pole", "pendubot", "double_pendulum",
                                                      "cart_double_pendulum", "unicycle", "linear_system", "ode", "external"});
  CHECK(typesOf(policies()) == std::vector<std::string>{"rbf", "linear"});
  CHECK(typesOf(costs()) ==
        std::vector<std::string>{"pendulum_distance", "cart_pole_distance", "double_pendulum_distance",
                                 "cart_double_pendulum_distance", "unicycle_distance", "saturating",
                                         "quadratic", "linear", "hinge", "sum"});
  CHECK(typesOf(dynamicsModels()) == std::vector<std::string>{"gp"});
  for (const auto& e : plants().entries()) {
    INFO(e.type);
    CHECK_FALSE(e.description.empty());
    REQUIRE(e.block);
    CHECK(e.block->kind == spec::Kind::Object);
  }
  CHECK(&plants().find("unicycle") == &plants().entries()[5]);
  CHECK_THROWS_MATCHES(plants().find("segway"), InvalidArgument,
                       MessageHas("unknown plant type 'segway'; known types: pendulum, cart_pole, "
                                  "pendubot, double_pendulum, cart_double_pendulum, unicycle"));
  CHECK_THROWS_MATCHES(policies().find("mlp"), InvalidArgument,
                       MessageHas("unknown policy type 'mlp'; known types: rbf, linear"));
  CHECK_THROWS_MATCHES(costs().find(""), InvalidArgument, MessageHas("unknown cost type ''"));
  CHECK_THROWS_MATCHES(dynamicsModels().find("nn"), InvalidArgument,
                       MessageHas("unknown dynamics model type 'nn'; known types: gp"));
}

TEST_CASE("every plant entry builds the documented plant from its defaults", "[scenario][registry]") {
  const auto documented = documentedPlants();
  // All but linear_system, ode and external, whose states come from the file and which have
  // no defaults.
  REQUIRE(documented.size() + 3 == plants().entries().size());
  for (const char* type : {"linear_system", "ode", "external"})
    CHECK_THROWS_MATCHES(defaultPlant(plants().find(type)), spec::InputError,
                         MessageHas("field 'parameters': missing required field"));
  Rng rng(101);
  for (const auto& d : documented) {
    INFO(d.type);
    const auto plant = defaultPlant(plants().find(d.type));
    CHECK(plant->stateDim() == static_cast<Index>(d.states.size()));
    CHECK(plant->controlDim() == d.controls);
    CHECK(plant->stateNames() == d.states);
    CHECK(plant->augmentedNames() == d.augmented);
    // The entry's description names the state, as `pilco list` shows it.
    if (d.type != "unicycle") {
      CHECK_THAT(plants().find(d.type).description, Catch::Contains("state " + join(d.states)));
    }
    // The default parameters are the plant's own defaults: the same right-hand side.
    for (int k = 0; k < 3; ++k) {
      const Vec z = rng.normalVector(plant->stateDim());
      const Vec u = rng.normalVector(plant->controlDim());
      CHECK(bitEqual(plant->derivative(z, u), d.reference->derivative(z, u)));
    }
  }
}

TEST_CASE("plant parameters in a scenario reach the plant", "[scenario][registry]") {
  const Scenario sc = parseLines(withLinesAfter(cartPoleLines(), 4, {"  parameters: {pole_length: 0.7, friction: 0}"}));
  const auto* cp = dynamic_cast<const CartPole*>(sc.dynamics.get());
  REQUIRE(cp != nullptr);
  CHECK(cp->params().pole_length == 0.7);
  CHECK(cp->params().friction == 0.0);
  CHECK(cp->params().cart_mass == CartPoleParams{}.cart_mass);
  CHECK(cp->params().gravity == CartPoleParams{}.gravity);
  CHECK(sc.effective["plant"]["parameters"]["cart_mass"].Scalar() == "0.5");
}

TEST_CASE("the plants of the scenario files match the original dynamics", "[scenario][registry][reference]") {
  for (const auto& c : configCases()) {
    INFO(c.file);
    Scenario sc = loadScenario(configPath(c.file));
    if (c.tag == "unicycle") {
      // The file uses the energy-conserving equations; the reference needs the original's.
      const std::string text = readText(configPath(c.file));
      sc = parseScenario(replaced(text, "equations: physical", "equations: original"), c.file);
      const auto* unicycle = dynamic_cast<const Unicycle*>(sc.dynamics.get());
      REQUIRE(unicycle != nullptr);
      CHECK(unicycle->model() == UnicycleModel::Original);
    }
    const std::string file = "scenario_" + c.tag + "_dynamics.json";
    for (const auto& rc : referenceCases(file)) {
      const std::string name = rc["name"].as<std::string>();
      const Vec z = vector(rc["inputs"]["z"]);
      const Vec u = vector(rc["inputs"]["u"]);
      REQUIRE(z.size() == sc.dynamics->stateDim());
      REQUIRE(u.size() == sc.dynamics->controlDim());
      requireClose(sc.dynamics->derivative(z, u), matrix(rc["outputs"]["dz"]), kRefRel, kRefAbs, name + " dz");
    }
  }
}

TEST_CASE("the physical unicycle differs from the original equations", "[scenario][registry][reference]") {
  const Scenario physical = loadScenario(configPath("unicycle.yaml"));
  double largest = 0.0;
  for (const auto& rc : referenceCases("scenario_unicycle_dynamics.json")) {
    const Vec z = vector(rc["inputs"]["z"]);
    const Vec u = vector(rc["inputs"]["u"]);
    const Vec expected = vector(rc["outputs"]["dz"]);
    const Vec actual = physical.dynamics->derivative(z, u);
    // The kinematic rows (angle rates, contact point velocity) are the same.
    CHECK((actual.tail(7) - expected.tail(7)).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + expected.tail(7).cwiseAbs().maxCoeff()));
    largest = std::max(largest, ((actual - expected).cwiseAbs().array() / (1.0 + expected.cwiseAbs().array())).maxCoeff());
  }
  // C_f differs from C_w by a factor 17: the accelerations differ well beyond rounding.
  CHECK(largest > 1e-3);
}

TEST_CASE("the costs of the scenario files match the original losses", "[scenario][registry][reference]") {
  for (const auto& c : configCases()) {
    INFO(c.file);
    const YAML::Node root = loadReference("scenario_" + c.tag + "_loss.json");
    const YAML::Node refCost = root["cost"];
    const double refWidth = number(refCost["width"]);
    Scenario sc = loadScenario(configPath(c.file));
    if (sc.costBlock["width"].IsSequence()) {
      // A file that searches on the original's width averaged with others keeps the original's
      // among them and states its success test at it; its loss is then the original's at it.
      const std::vector<double> widths = costWidths(sc.costBlock["width"]);
      CHECK(std::find(widths.begin(), widths.end(), refWidth) != widths.end());
      CHECK(sc.effective["learning"]["success"]["at_width"].as<double>() == refWidth);
      sc = loadScenario(configPath(c.file), {"cost.width=" + formatShortest(refWidth)});
    }
    // The file's cost settings are those of the settings file.
    CHECK(sc.costBlock["width"].as<double>() == refWidth);
    CHECK(sc.costBlock["exploration"].as<double>() == number(refCost["expl"]));
    CHECK(sc.costBlock["discount"].as<double>() == number(refCost["gamma"]));
    const Vec p = vector(refCost["p"]);
    const std::vector<double> lengths = costLengths(sc);
    REQUIRE(static_cast<Index>(lengths.size()) == p.size());
    for (std::size_t i = 0; i < lengths.size(); ++i) CHECK(lengths[i] == p(static_cast<Index>(i)));
    // The file's indices.state is the original's dyno, in order.
    const std::vector<Index> dyno = indices(root["plant_dyno"]);
    if (c.tag == "unicycle") {
      std::vector<std::string> names;
      for (const Index i : dyno) names.push_back(kOriginalUnicycleState[static_cast<std::size_t>(i)]);
      CHECK(sc.predicted == names);
    } else {
      // The other plants' full state is the ODE state, in the original's order.
      CHECK(sc.predictedInFull == dyno);
      CHECK(sc.layout.angles == indices(refCost["angle"]));
    }
    REQUIRE(static_cast<Index>(sc.predicted.size()) == root["state_dim"].as<Index>());

    const auto cost = buildCost(sc);
    REQUIRE(cost->dim() == static_cast<Index>(sc.predicted.size()));
    for (const auto& rc : root["cases"]) {
      const std::string name = rc["name"].as<std::string>();
      const Vec m = vector(rc["inputs"]["m"]);
      const Mat s = matrix(rc["inputs"]["s"]);
      const auto& out = rc["outputs"];
      const CostMoments r = cost->evaluate(m, s, Derivatives::Input);
      requireClose(Mat::Constant(1, 1, r.L), matrix(out["L"]), kRefRel, kRefAbs, name + " L");
      requireClose(r.dLdm, matrix(out["dLdm"]), kRefRel, kRefAbs, name + " dLdm");
      // In symmetric form: the original's chain rule puts some cross terms into only one of
      // the columns (i, j) and (j, i).
      requireClose(r.dLds, symmetricColumns(matrix(out["dLds"]), m.size()), kRefRel, kRefAbs, name + " dLds");
      requireClose(Mat::Constant(1, 1, r.S), matrix(out["S"]), kRefRel, kRefAbs, name + " S");
    }
  }
}

TEST_CASE("a cost placed into a permuted state is the same function", "[scenario][registry][cost]") {
  // Canonical cart-pole order (x, v, dtheta, theta) and the scenario's (theta, x, v, dtheta):
  // entry k of the permuted state is entry perm[k] of the canonical one.
  const std::vector<Index> perm{3, 0, 1, 2};
  auto lines = withLine(cartPoleLines(), 8, "  state: [theta, x, v, dtheta]");
  lines = withLine(lines, 12, "  difference_targets: [theta, x, v, dtheta]");
  const Scenario permuted = parseLines(lines);
  CHECK(permuted.predictedInFull == std::vector<Index>{3, 0, 1, 2});
  CHECK(permuted.layout.angles == std::vector<Index>{0});
  CHECK(permuted.layout.policyInputs == std::vector<Index>{1, 2, 3, 4, 5});
  const Scenario canonical = parseLines(cartPoleLines());
  const auto a = buildCost(canonical);
  const auto b = buildCost(permuted);

  // The same cost built directly, and from the library's canonical loss_cp.
  const Vec target = (Vec(4) << 0.0, 0.0, 0.0, std::numbers::pi).finished();
  const auto placed = placeDistanceCost({{"theta", "x", "v", "dtheta"}, {"theta"}}, "cart_pole_distance",
                                        {"x", "v", "dtheta", "theta"}, {"theta"},
                                        DistanceCost::cartPoleQ(0.5), target, {0.25}, 0.0);
  const DistanceCost library(target, {3}, DistanceCost::cartPoleQ(0.5), {0.25});

  Rng rng(23);
  for (int k = 0; k < 4; ++k) {
    INFO("point " << k);
    Vec m = rng.normalVector(4);
    m(3) += std::numbers::pi * (k % 2);
    const Mat s = rng.spdMatrix(4, 0.05);
    Vec pm(4);
    Mat ps(4, 4);
    for (Index i = 0; i < 4; ++i) {
      pm(i) = m(perm[static_cast<std::size_t>(i)]);
      for (Index j = 0; j < 4; ++j) ps(i, j) = s(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(j)]);
    }
    const CostMoments ra = a->evaluate(m, s, Derivatives::Input);
    const CostMoments rl = library.evaluate(m, s, Derivatives::Input);
    CHECK(ra.L == Approx(rl.L).epsilon(1e-14));
    for (const Cost* cost : std::vector<const Cost*>{b.get(), placed.get()}) {
      const CostMoments rb = cost->evaluate(pm, ps, Derivatives::Input);
      CHECK(rb.L == Approx(ra.L).epsilon(1e-12));
      CHECK(rb.S == Approx(ra.S).epsilon(1e-12));
      RowVec dm(4), ds(16);
      for (Index i = 0; i < 4; ++i) {
        const Index pi = perm[static_cast<std::size_t>(i)];
        dm(i) = ra.dLdm(pi);
        for (Index j = 0; j < 4; ++j) ds(i + 4 * j) = ra.dLds(pi + 4 * perm[static_cast<std::size_t>(j)]);
      }
      requireClose(rb.dLdm, dm, 1e-10, 1e-13, "dLdm permuted");
      requireClose(rb.dLds, ds, 1e-10, 1e-13, "dLds permuted");
    }
    // And at points: the cost of the permuted state.
    const Vec x = rng.normalVector(4);
    Vec px(4);
    for (Index i = 0; i < 4; ++i) px(i) = x(perm[static_cast<std::size_t>(i)]);
    CHECK(b->pointCost(px) == Approx(a->pointCost(x)).epsilon(1e-13));
  }
}

TEST_CASE("placeDistanceCost needs only the variables the cost weighs", "[scenario][registry][cost]") {
  const Vec target = (Vec(4) << 0.0, 0.0, 0.0, std::numbers::pi).finished();
  const Mat q = DistanceCost::cartPoleQ(0.5);
  const auto place = [&](const CostContext& context) {
    return placeDistanceCost(context, "cart_pole_distance", {"x", "v", "dtheta", "theta"}, {"theta"}, q,
                             target, {0.25}, 0.0);
  };
  // loss_cp weighs x and theta only; a state with extra variables is fine.
  const auto small = place({{"theta", "x"}, {"theta"}});
  const auto extra = place({{"y", "x", "theta", "dtheta"}, {"theta"}});
  const DistanceCost library(target, {3}, q, {0.25});
  Rng rng(29);
  for (int k = 0; k < 3; ++k) {
    const Vec x = 2.0 * rng.normalVector(4);  // canonical (x, v, dtheta, theta)
    const double expected = library.pointCost(x);
    CHECK(small->pointCost((Vec(2) << x(3), x(0)).finished()) == Approx(expected).epsilon(1e-13));
    CHECK(extra->pointCost((Vec(4) << 5.0 * k, x(0), x(3), x(2)).finished()) == Approx(expected).epsilon(1e-13));
  }
  // Another variable declared an angle adds sin/cos entries the cost does not weigh.
  const auto twoAngles = place({{"x", "v", "dtheta", "theta"}, {"x", "theta"}});
  for (int k = 0; k < 3; ++k) {
    const Vec x = 2.0 * rng.normalVector(4);
    CHECK(twoAngles->pointCost(x) == Approx(library.pointCost(x)).epsilon(1e-13));
    const Mat s = rng.spdMatrix(4, 0.1);
    CHECK(twoAngles->evaluate(x, s).L == Approx(library.evaluate(x, s).L).epsilon(1e-12));
  }
  CHECK_THROWS_MATCHES(place({{"v", "theta"}, {"theta"}}), InvalidArgument,
                       MessageHas("cost 'cart_pole_distance' needs the variable 'x' in indices.state"));
  CHECK_THROWS_MATCHES(place({{"x", "theta"}, {}}), InvalidArgument,
                       MessageHas("needs the variable 'theta' in indices.angles (and indices.state)"));
  CHECK_THROWS_MATCHES(placeDistanceCost({{"x", "theta"}, {"theta"}}, "c", {"x", "theta"}, {"theta"},
                                         Mat::Identity(3, 3), Vec::Zero(2), {1.0}, 0.0),
                       InvalidArgument, MessageHas("internal geometry has the wrong size"));
}

TEST_CASE("a linear system is described by its file", "[scenario][registry][linear]") {
  const Scenario sc = loadScenario(repositoryRoot() / "examples" / "mass_spring_damper.yaml");
  CHECK(sc.plantType == "linear_system");
  CHECK(sc.odeStates == std::vector<std::string>{"x", "v"});
  CHECK(sc.controls == std::vector<std::string>{"u"});
  // dz/dt = A z + B u with A = [[0, 1], [-2, -0.5]], B = [[0], [1]].
  const Vec z = (Vec(2) << 0.3, -1.25).finished();
  const Vec u = Vec::Constant(1, 0.75);
  const Vec dz = sc.dynamics->derivative(z, u);
  CHECK(dz(0) == -1.25);
  CHECK(dz(1) == -2.0 * 0.3 + 0.5 * 1.25 + 0.75);

  const std::vector<std::string> head{"plant:", "  type: linear_system", "  parameters:",
                                      "    state_names: [p, q]"};
  const auto scenario = [&](const std::string& a, const std::string& b) {
    std::vector<std::string> lines = head;
    for (const std::string& l : std::vector<std::string>{
             "    A: " + a, "    B: " + b, "  sampling_time: 0.1", "  measurement_noise_std: [0, 0]",
          std::string("indices: {state: [p, q], dynamics_inputs: [p, q], policy_inputs: [p, q], "
                      "difference_targets: [p, q]}"),
          std::string("start: {mean: [0, 0], std: [1, 1]}"),
          std::string("policy: {type: linear, max_control: [1, 2]}"),
          std::string("cost: {type: saturating, target: [0, 0], weights: [[1, 0], [0, 1]]}"),
          std::string("dynmodel: {type: gp}"), std::string("learning: {horizon: 3, iterations: 1}")}) {
      lines.push_back(l);
    }
    return lines;
  };
  const Scenario two = parseLines(scenario("[[0, 1], [-1, 0]]", "[[1, 0], [0, 1]]"));
  CHECK(two.controls == std::vector<std::string>{"u1", "u2"});
  CHECK_THROWS_MATCHES(parseLines(scenario("[[0, 1]]", "[[1, 0], [0, 1]]")), spec::InputError,
                       MessageAt("test.yaml:4:5: field 'plant.parameters': linear system: A is 1 x 2, expected 2 x 2"));
  CHECK_THROWS_MATCHES(parseLines(scenario("[[0, 1], [1]]", "[[1, 0], [0, 1]]")), spec::InputError,
                       MessageHas("field 'plant.parameters': A: row 2 has 1 numbers, expected 2"));
}

TEST_CASE("the cost's common keys and the dynamics model's settings are typed once, at load",
          "[scenario][registry]") {
  std::string text = readText(configPath("pendulum.yaml"));
  const std::string dynmodel = "  inducing_points: 300";
  REQUIRE(text.find(dynmodel) != std::string::npos);
  text.replace(text.find(dynmodel), dynmodel.size(),
               "  inducing_points: 120\n  sparse_iterations: 77\n  signal_to_noise: 250\n"
               "  sparse_memory: 50\n  sparse_scaling: step\n  sparse_stall_iterations: 0\n"
               "  sparse_skip_predicted_rejections: true\n  sparse_objective: vfe");
  const std::string costType = "  type: pendulum_distance";
  REQUIRE(text.find(costType) != std::string::npos);
  text.replace(text.find(costType), costType.size(), costType + "\n  discount: 0.9\n  exploration: -0.2");
  const Scenario sc = parseScenario(text, "typed.yaml");
  CHECK(sc.cost.discount == 0.9);
  CHECK(sc.cost.exploration == -0.2);
  CHECK(sc.dynamicsModel.inducingPoints == 120);
  CHECK(sc.dynamicsModel.sparseIterations == 77);
  CHECK(sc.dynamicsModel.signalToNoise == 250);
  CHECK(sc.dynamicsModel.sparseMemory == 50);
  CHECK(sc.dynamicsModel.sparseStepScaling);
  CHECK(sc.dynamicsModel.sparseStallIterations == 0);
  CHECK(sc.dynamicsModel.sparseSkipPredictedRejections);
  CHECK(sc.dynamicsModel.sparseObjective == InducingObjective::Variational);
  // Defaults are filled in from the one declaration.
  CHECK(sc.dynamicsModel.fullIterations == 300);
  CHECK(sc.dynamicsModel.sparseStallTolerance == 1e-4);
  CHECK(sc.dynamicsModel.sharedInducing);
  CHECK(sc.dynamicsModel.lengthScaleRatio == 100);
  const Scenario plain = loadScenario(configPath("pendulum.yaml"));
  CHECK(plain.cost.discount == 1.0);
  CHECK(plain.cost.exploration == 0.0);
  CHECK(plain.dynamicsModel.sparseObjective == InducingObjective::Fitc);
  // Every cost type takes the common keys, declared once for all of them.
  for (const auto& entry : costs().entries()) {
    INFO(entry.type);
    for (const auto& key : commonCostKeys()) {
      const bool own = std::any_of(entry.block->properties.begin(), entry.block->properties.end(),
                                   [&](const spec::Property& p) { return p.name == key.name; });
      CHECK_FALSE(own);
    }
  }
  CHECK_THROWS_AS(parseScenario(std::string(text).replace(text.find("discount: 0.9"), 13, "discount: 1.5"), "bad.yaml"),
                  InvalidArgument);
}

namespace {

/// The pendulum scenario with its cost block replaced by `cost` (YAML lines, indented by two).
Scenario pendulumWithCost(const std::string& cost) {
  std::string text = readText(configPath("pendulum.yaml"));
  const std::string block = "  type: pendulum_distance             # loss_pendulum: tip to upright\n  length: 1\n  width: 0.5\n";
  REQUIRE(text.find(block) != std::string::npos);
  text.replace(text.find(block), block.size(), cost);
  return parseScenario(text, "costs.yaml");
}

}  // namespace

TEST_CASE("the quadratic, linear and hinge costs are built from a scenario's cost block", "[scenario][registry][cost]") {
  const Vec x = (Vec(2) << 0.5, 2.5).finished();  // dtheta, theta
  {
    const Scenario sc = pendulumWithCost("  type: quadratic\n  target: [0, 3]\n  weights: [[1, 0], [0, 2]]\n");
    CHECK(buildCost(sc)->pointCost(x) == Approx(0.25 + 2 * 0.25).epsilon(1e-15));
  }
  {
    const Scenario sc = pendulumWithCost("  type: linear\n  slope: [1, -1]\n  offset: [0, 1]\n");
    CHECK(buildCost(sc)->pointCost(x) == Approx(0.5 - 1.5).epsilon(1e-15));
  }
  {
    const Scenario sc = pendulumWithCost("  type: hinge\n  state: theta\n  lower: 1\n  upper: 2\n  slope: 3\n");
    CHECK(buildCost(sc)->pointCost(x) == Approx(3 * 0.5).epsilon(1e-15));
    CHECK(buildCost(sc)->pointCost((Vec(2) << 9.0, 1.5).finished()) == 0.0);  // between the corners
  }
  {
    // One-sided, with exploration: the spread lowers the expected cost.
    const Scenario sc = pendulumWithCost("  type: hinge\n  state: dtheta\n  upper: 0\n  exploration: -1\n");
    const auto cost = buildCost(sc);
    CHECK(cost->pointCost(x) == Approx(0.5).epsilon(1e-15));
    const Mat s = Mat::Identity(2, 2) * 0.1;
    const auto plain = buildCost(pendulumWithCost("  type: hinge\n  state: dtheta\n  upper: 0\n"));
    CHECK(cost->evaluate(x, s).L < plain->evaluate(x, s).L);
  }
  {
    const Scenario sc = pendulumWithCost(
        "  type: sum\n  terms:\n    - {type: linear, slope: [1, -1], offset: [0, 1]}\n"
        "    - {type: hinge, state: theta, lower: 1, upper: 2, slope: 3}\n");
    CHECK(buildCost(sc)->pointCost(x) == Approx(0.5 - 1.5 + 3 * 0.5).epsilon(1e-15));
    CHECK_THROWS_WITH(pendulumWithCost("  type: sum\n  terms:\n    - {type: pendulum_distance}\n"),
                      Catch::Matchers::Contains("unknown type 'pendulum_distance'; known types: quadratic, linear, hinge"));
  }
  // Wrong sizes and names are load errors, naming the field.
  CHECK_THROWS_WITH(pendulumWithCost("  type: quadratic\n  target: [0]\n  weights: [[1, 0], [0, 2]]\n"),
                    Catch::Matchers::Contains("cost.target has 1 entries, expected 2"));
  CHECK_THROWS_WITH(pendulumWithCost("  type: hinge\n  state: omega\n  upper: 1\n"),
                    Catch::Matchers::Contains("'omega' is not a predicted variable"));
  CHECK_THROWS_WITH(pendulumWithCost("  type: hinge\n  state: theta\n  lower: 2\n  upper: 1\n"),
                    Catch::Matchers::Contains("above cost.upper"));
}

TEST_CASE("a list of cost widths averages the saturating costs of each width", "[scenario][registry][cost]") {
  const Scenario one = loadScenario(configPath("pendubot.yaml"), {"cost.width=0.25"});
  const Scenario other = loadScenario(configPath("pendubot.yaml"), {"cost.width=1"});
  const Scenario both = loadScenario(configPath("pendubot.yaml"), {"cost.width=[0.25, 1]"});
  REQUIRE(both.costBlock["width"].IsSequence());
  const auto c1 = buildCost(one), c2 = buildCost(other), c12 = buildCost(both);
  Rng rng(7);
  const Index D = c12->dim();
  for (int k = 0; k < 5; ++k) {
    const Vec m = 1.5 * rng.normalVector(D);
    const Mat s = rng.spdMatrix(D, 0.3);
    const CostMoments r1 = c1->evaluate(m, s, Derivatives::Input);
    const CostMoments r2 = c2->evaluate(m, s, Derivatives::Input);
    const CostMoments r = c12->evaluate(m, s, Derivatives::Input);
    CHECK(r.L == Approx(0.5 * (r1.L + r2.L)).epsilon(1e-13));
    CHECK(r.dLdm.isApprox(0.5 * (r1.dLdm + r2.dLdm), 1e-12));
    CHECK(r.dLds.isApprox(0.5 * (r1.dLds + r2.dLds), 1e-12));
    CHECK(std::abs(r1.L - r2.L) > 1e-3);  // the widths differ where these states are
  }
  // A width must be positive, in a list as alone.
  CHECK_THROWS_WITH(loadScenario(configPath("pendubot.yaml"), {"cost.width=[0.25, -1]"}),
                    Catch::Contains("cost.width"));
  CHECK_THROWS_WITH(loadScenario(configPath("pendubot.yaml"), {"cost.width=[]"}),
                    Catch::Contains("cost.width"));
}
