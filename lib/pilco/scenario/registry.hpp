#pragma once
// The component registries: plants, policies, costs and dynamics models, chosen in a scenario
// file by their `type:` key. Every entry describes itself (name, description, the spec of its
// parameters with types, defaults and bounds), which feeds the loader, `pilco list` and the
// JSON Schema. All entries are registered explicitly in registry.cpp, one function per family
// (no static self-registration, which a static library would silently drop).
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pilco/core/random.hpp"
#include "pilco/core/types.hpp"
#include "pilco/cost/cost.hpp"
#include "pilco/gp/training_options.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/plant/dynamics.hpp"
#include "pilco/policy/policy.hpp"

namespace pilco {

/// What a policy is built from: its inputs (names and their Gaussian distribution at the start
/// state, from which the original initialises RBF centres), the number of controls, and the
/// random generator for the initial parameters.
struct PolicyContext {
  std::vector<std::string> inputNames;
  Vec inputMean;
  Mat inputCovariance;
  Index controlDim = 0;
  Rng* rng = nullptr;
};

/// What a cost is built from: the names of the state it takes (the predicted state, in order)
/// and which of them are angles.
struct CostContext {
  std::vector<std::string> stateNames;
  std::vector<std::string> angleNames;
};

/// How a policy type is kept in a policy file: the layout of its section, and the conversions
/// between the file's parameters and the (unsquashed) policy.
struct PolicyFileFormat {
  PolicyFileLayout layout;
  /// The policy of the file's parameters (validated against the layout).
  std::function<std::unique_ptr<Policy>(const PolicyFileData& data)> read;
  /// Fills in data.parameters if `inner` is a policy of this type; false otherwise.
  std::function<bool(const Policy& inner, PolicyFileData& data)> write;
};

/// `Extra`: what a family's entries declare besides their block and builder (a policy type:
/// its file format).
template <class Product, class Context, class Extra = std::monostate>
struct ComponentEntry {
  std::string type;
  std::string description;
  /// The keys of the component's block besides `type` (an object spec).
  spec::NodePtr block;
  /// Builds the component from its validated block (defaults filled in).
  std::function<Product(const YAML::Node& block, const Context& context)> build;
  Extra extra{};
};

template <class Product, class Context, class Extra = std::monostate>
class Registry {
 public:
  using Entry = ComponentEntry<Product, Context, Extra>;

  explicit Registry(std::string family) : family_(std::move(family)) {}
  void add(Entry entry) { entries_.push_back(std::move(entry)); }
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] const std::string& family() const { return family_; }
  /// The entry of `type`, or nullptr.
  [[nodiscard]] const Entry* lookup(std::string_view type) const {
    for (const auto& e : entries_)
      if (e.type == type) return &e;
    return nullptr;
  }
  /// The entries' types in registration order: "a, b, c".
  [[nodiscard]] std::string typeList() const {
    std::string known;
    for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.type;
    return known;
  }
  /// The entry of `type`; throws InvalidArgument listing the known types.
  [[nodiscard]] const Entry& find(const std::string& type) const {
    if (const Entry* e = lookup(type)) return *e;
    throw InvalidArgument("unknown " + family_ + " type '" + type + "'; known types: " + typeList());
  }
  /// The spec of a block choosing one of the entries by `type`; `common` keys are accepted
  /// by every type (after the type's own keys).
  [[nodiscard]] spec::NodePtr choiceSpec(const std::string& description,
                                         const std::vector<spec::Property>& common = {}) const {
    std::vector<std::pair<std::string, spec::NodePtr>> alternatives;
    for (const auto& e : entries_) {
      auto described = std::make_shared<spec::Node>(*e.block);
      described->description = e.description;
      described->properties.insert(described->properties.end(), common.begin(), common.end());
      alternatives.emplace_back(e.type, described);
    }
    return spec::choice(description, std::move(alternatives));
  }

 private:
  std::string family_;
  std::vector<Entry> entries_;
};

struct NoContext {};

using PlantRegistry = Registry<std::shared_ptr<const Dynamics>, NoContext>;
using PolicyRegistry = Registry<std::unique_ptr<Policy>, PolicyContext, PolicyFileFormat>;
using CostRegistry = Registry<std::unique_ptr<Cost>, CostContext>;
/// The dynamics model's settings, from its block; the training stage builds the model.
using DynamicsModelSettings = GpTrainingOptions;
using DynamicsModelRegistry = Registry<DynamicsModelSettings, NoContext>;

/// The keys every cost block has besides its type's own (UCB exploration, discount),
/// declared once for all cost types.
std::vector<spec::Property> commonCostKeys();
/// The widths of a validated saturating cost's `width`: one number or a list (averaged).
std::vector<double> costWidths(const YAML::Node& width);

/// The registries with every built-in component.
const PlantRegistry& plants();
const PolicyRegistry& policies();
/// The file layouts of the registered policy types, for reading and writing policy files.
PolicyFileLayouts policyFileLayouts();
const CostRegistry& costs();
const DynamicsModelRegistry& dynamicsModels();

}  // namespace pilco
