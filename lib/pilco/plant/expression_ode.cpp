#include "pilco/plant/expression_ode.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include <muParser.h>

#include "pilco/core/error.hpp"

namespace pilco {

struct ExpressionOde::Parsers {
  std::vector<double> state, control;  // the variables the expressions read
  std::vector<mu::Parser> derivatives;
};

namespace {

bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace

std::vector<std::string> ExpressionOde::controlNames(Index controls) {
  std::vector<std::string> out;
  for (Index i = 0; i < controls; ++i) out.push_back(controls == 1 ? "u" : "u" + std::to_string(i + 1));
  return out;
}

ExpressionOde::ExpressionOde(std::vector<std::string> stateNames, Index controls, std::vector<std::string> angles,
                             std::vector<OdeConstant> constants, std::vector<std::string> derivatives)
    : names_(std::move(stateNames)), controls_(controls), parsers_(std::make_unique<Parsers>()) {
  if (names_.empty()) throw InvalidArgument("state_names: at least one state");
  if (controls_ < 1) throw InvalidArgument("controls: at least 1");
  if (derivatives.size() != names_.size())
    throw InvalidArgument("derivatives: " + std::to_string(derivatives.size()) + " expressions for " +
                          std::to_string(names_.size()) + " states (one per state, in state_names order)");
  std::set<std::string> taken;
  const auto claim = [&](const std::string& name, const std::string& what) {
    if (!isIdentifier(name))
      throw InvalidArgument(what + " '" + name + "' is not a name an expression can use (letters, digits, _; not first a digit)");
    if (!taken.insert(name).second) throw InvalidArgument(what + " '" + name + "' is used twice");
  };
  for (const auto& n : names_) claim(n, "state name");
  const std::vector<std::string> uNames = controlNames(controls_);
  for (const auto& n : uNames) claim(n, "the control name");
  for (const auto& c : constants) {
    claim(c.name, "constant");
    if (!std::isfinite(c.value)) throw InvalidArgument("constant '" + c.name + "' is not finite");
  }
  angles_ = angleIndices(names_, angles);
  Parsers& p = *parsers_;
  p.state.assign(names_.size(), 0.0);
  p.control.assign(uNames.size(), 0.0);
  p.derivatives.resize(names_.size());
  for (std::size_t k = 0; k < derivatives.size(); ++k) {
    mu::Parser& parser = p.derivatives[k];
    try {
      for (std::size_t i = 0; i < names_.size(); ++i) parser.DefineVar(names_[i], &p.state[i]);
      for (std::size_t i = 0; i < uNames.size(); ++i) parser.DefineVar(uNames[i], &p.control[i]);
      for (const auto& c : constants) parser.DefineConst(c.name, c.value);
      parser.SetExpr(derivatives[k]);
      (void)parser.Eval();  // parses now: errors here, not in the middle of a rollout
    } catch (const mu::Parser::exception_type& e) {
      const int pos = e.GetPos();
      throw ExpressionError("d" + names_[k] + "/dt: " + e.GetMsg(), k, pos < 0 ? 0 : static_cast<std::size_t>(pos));
    }
  }
}

ExpressionOde::~ExpressionOde() = default;

void ExpressionOde::doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                                 Eigen::Ref<Vec> dz) const {
  const std::lock_guard<std::mutex> guard(mutex_);
  Parsers& p = *parsers_;
  for (Index i = 0; i < z.size(); ++i) p.state[static_cast<std::size_t>(i)] = z(i);
  for (Index i = 0; i < u.size(); ++i) p.control[static_cast<std::size_t>(i)] = u(i);
  for (std::size_t k = 0; k < p.derivatives.size(); ++k) {
    double value = 0;
    try {
      value = p.derivatives[k].Eval();
    } catch (const mu::Parser::exception_type& e) {
      throw NumericalError("d" + names_[k] + "/dt: " + e.GetMsg());
    }
    dz(static_cast<Index>(k)) = value;
  }
}

}  // namespace pilco
