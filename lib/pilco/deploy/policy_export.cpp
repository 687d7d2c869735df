#include "pilco/deploy/policy_export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "pilco/core/error.hpp"
#include "pilco/gp/moment_matching.hpp"

namespace pilco {

namespace {

/// Exactly the double: 17 significant digits read back to the same value.
std::string exact(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  std::string s = text;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // a double literal, not an int
  return s;
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 64 || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string commentSafe(std::string s) {
  for (std::size_t at = s.find("*/"); at != std::string::npos; at = s.find("*/")) s.replace(at, 2, "* /");
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string stringLiterals(const std::vector<std::string>& names) {
  std::string out = "{";
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i > 0 ? ", \"" : "\"");
    for (const char c : names[i]) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    out += "\"";
  }
  return out + "}";
}

std::string array(const Vec& v) {
  std::string out = "{";
  for (Index i = 0; i < v.size(); ++i) out += (i > 0 ? ", " : "") + exact(v(i));
  return out + "}";
}

std::string matrix(const Mat& m) {
  std::string out = "{\n";
  for (Index r = 0; r < m.rows(); ++r) out += "    " + array(m.row(r).transpose()) + (r + 1 < m.rows() ? ",\n" : "\n");
  return out + "  }";
}

}  // namespace

Vec controlAtState(const Scenario& sc, const Policy& policy, const Vec& state) {
  if (state.size() != static_cast<Index>(sc.predicted.size()))
    throw InvalidArgument("a state has " + std::to_string(state.size()) + " values, the scenario's indices.state " +
                          std::to_string(sc.predicted.size()));
  const Vec augmented = augmentPredicted(sc, state);
  Vec input(static_cast<Index>(sc.layout.policyInputs.size()));
  for (std::size_t i = 0; i < sc.layout.policyInputs.size(); ++i)
    input(static_cast<Index>(i)) = augmented(sc.layout.policyInputs[i]);
  return policy.control(input);
}

std::string policyHeaderC(const Scenario& sc, const Policy& policy, const std::string& prefix,
                          const std::string& origin) {
  if (!isIdentifier(prefix)) throw InvalidArgument("--name '" + prefix + "' is not a C identifier");
  const Policy* inner = &policy;
  const Vec* maxU = nullptr;
  if (const auto* squashed = dynamic_cast<const SquashedPolicy*>(&policy)) {
    inner = &squashed->inner();
    maxU = &squashed->maxU();
  }
  const auto* rbf = dynamic_cast<const RbfPolicy*>(inner);
  const auto* linear = dynamic_cast<const LinearPolicy*>(inner);
  if (rbf == nullptr && linear == nullptr)
    throw InvalidArgument("only linear and RBF policies, squashed or not, can be exported");
  const std::string P = upper(prefix);
  const Index S = static_cast<Index>(sc.predicted.size());
  const Index D = inner->inputDim(), E = policy.outputDim();

  std::string h;
  h += "/* " + prefix + ".h: a pilco policy as dependency-free C99 (libm only).\n";
  h += " * Written by `pilco export` from " + commentSafe(origin) + ", scenario '" + commentSafe(sc.name) + "'.\n";
  h += " * " + std::string(rbf ? "RBF" : "linear") + " policy" + (maxU ? ", squashed to +-max_control" : "") + ".\n";
  h += " * Call " + prefix + "(state, control): state in the order of " + prefix + "_state_names (the\n";
  h += " * scenario's indices.state), control in the order of " + prefix + "_control_names.\n */\n";
  h += "#ifndef " + P + "_H\n#define " + P + "_H\n\n#include <math.h>\n\n";
  h += "#define " + P + "_STATE_DIM " + std::to_string(S) + "\n";
  h += "#define " + P + "_CONTROL_DIM " + std::to_string(E) + "\n\n";
  h += "static const char* const " + prefix + "_state_names[" + P + "_STATE_DIM] = " + stringLiterals(sc.predicted) + ";\n";
  h += "static const char* const " + prefix + "_control_names[" + P + "_CONTROL_DIM] = " + stringLiterals(sc.controls) + ";\n\n";

  // The policy inputs from the state: the state, the sine and cosine of each angle (the order
  // of augmentPredicted), then indices.policy_inputs.
  std::vector<std::string> augmented;
  for (Index i = 0; i < S; ++i) augmented.push_back("state[" + std::to_string(i) + "]");
  for (const std::string& angle : sc.angles) {
    const auto at = std::find(sc.predicted.begin(), sc.predicted.end(), angle) - sc.predicted.begin();
    augmented.push_back("sin(state[" + std::to_string(at) + "])");
    augmented.push_back("cos(state[" + std::to_string(at) + "])");
  }

  if (rbf) {
    const GpPredictor predictor(rbf->model(), GpKind::MeanOnly);  // as the policy evaluates itself
    const Index n = rbf->centres().rows();
    h += "static const double " + prefix + "_centres[" + std::to_string(n) + "][" + std::to_string(D) +
         "] = " + matrix(rbf->centres()) + ";\n";
    Mat beta(E, n), invEll2(E, D);
    Vec sf2(E);
    for (Index a = 0; a < E; ++a) {
      const auto& o = predictor.outputs()[static_cast<std::size_t>(a)];
      beta.row(a) = o.beta.transpose();
      invEll2.row(a) = (-2.0 * o.logEll.array()).exp().matrix().transpose();
      sf2(a) = std::exp(2.0 * o.logSf);
    }
    h += "static const double " + prefix + "_beta[" + std::to_string(E) + "][" + std::to_string(n) + "] = " +
         matrix(beta) + ";\n";
    h += "static const double " + prefix + "_inverse_squared_lengths[" + std::to_string(E) + "][" +
         std::to_string(D) + "] = " + matrix(invEll2) + ";\n";
    h += "static const double " + prefix + "_signal_variance[" + std::to_string(E) + "] = " + array(sf2) + ";\n";
  } else {
    h += "static const double " + prefix + "_weights[" + std::to_string(E) + "][" + std::to_string(D) + "] = " +
         matrix(linear->weights()) + ";\n";
    h += "static const double " + prefix + "_bias[" + std::to_string(E) + "] = " + array(linear->bias()) + ";\n";
  }
  if (maxU) {
    // E[sat(v)] for v ~ N(mu, var): 9/8 m e^{-var/2} sin(mu) + 1/8 m e^{-9 var/2} sin(3 mu).
    const double var = rbf ? kMeanOnlyVariance : 0.0;
    h += "static const double " + prefix + "_max_control[" + std::to_string(E) + "] = " + array(*maxU) + ";\n";
    h += "static const double " + prefix + "_decay1 = " + exact(std::exp(-0.5 * var)) + ";\n";
    h += "static const double " + prefix + "_decay9 = " + exact(std::exp(-4.5 * var)) + ";\n";
  }
  h += "\nstatic inline void " + prefix + "(const double state[" + P + "_STATE_DIM], double control[" + P +
       "_CONTROL_DIM]) {\n";
  h += "  double input[" + std::to_string(D) + "];\n";
  for (std::size_t i = 0; i < sc.layout.policyInputs.size(); ++i)
    h += "  input[" + std::to_string(i) + "] = " +
         augmented[static_cast<std::size_t>(sc.layout.policyInputs[i])] + ";  /* " + commentSafe(sc.policyInputs[i]) +
         " */\n";
  h += "  for (int e = 0; e < " + P + "_CONTROL_DIM; ++e) {\n";
  if (rbf) {
    h += "    double v = 0.0;\n";
    h += "    for (int i = 0; i < (int)(sizeof " + prefix + "_centres / sizeof " + prefix + "_centres[0]); ++i) {\n";
    h += "      double r2 = 0.0;\n";
    h += "      for (int d = 0; d < " + std::to_string(D) + "; ++d) {\n";
    h += "        const double z = input[d] - " + prefix + "_centres[i][d];\n";
    h += "        r2 += z * z * " + prefix + "_inverse_squared_lengths[e][d];\n";
    h += "      }\n";
    h += "      v += " + prefix + "_beta[e][i] * exp(-0.5 * r2);\n";
    h += "    }\n";
    h += "    v *= " + prefix + "_signal_variance[e];\n";
  } else {
    h += "    double v = " + prefix + "_bias[e];\n";
    h += "    for (int d = 0; d < " + std::to_string(D) + "; ++d) v += " + prefix + "_weights[e][d] * input[d];\n";
  }
  if (maxU) {
    h += "    control[e] = " + prefix + "_max_control[e] * (9.0 / 8.0 * " + prefix + "_decay1 * sin(v) + 1.0 / 8.0 * " +
         prefix + "_decay9 * sin(3.0 * v));\n";
  } else {
    h += "    control[e] = v;\n";
  }
  h += "  }\n}\n\n#endif /* " + P + "_H */\n";
  return h;
}

}  // namespace pilco
