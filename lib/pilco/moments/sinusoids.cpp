#include "pilco/moments/sinusoids.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"

namespace pilco::detail {
namespace {

struct SinCos {
  double sin;
  double cos;
};

// sin and cos of x + q pi/2, exact in the phase (no rounded pi/2 is added to x).
SinCos shiftedSinCos(double x, int quarterTurns) {
  const double s = std::sin(x);
  const double c = std::cos(x);
  switch (quarterTurns & 3) {  // & 3 is the non-negative remainder mod 4, also for q < 0
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

// Per-term quantities shared by the first moments and the pairs.
struct TermState {
  double mean;    ///< f m_v (phase kept apart as quarter turns)
  double decay;   ///< exp(-f^2 s_vv / 2)
  SinCos shifted; ///< sin, cos of the mean including the phase
};

}  // namespace

GaussianMap sinusoidMoments(const Vec& m, const Mat& s, const std::vector<SinusoidTerm>& terms,
                            Index outputs, bool derivatives) {
  const Index d = m.size();
  const Index e = outputs;
  const auto nTerms = terms.size();

  GaussianMap g;
  g.M = Vec::Zero(e);
  g.S = Mat::Zero(e, e);
  g.C = Mat::Zero(d, e);
  if (derivatives) {
    g.dMdm = Mat::Zero(e, d);
    g.dMds = Mat::Zero(e, d * d);
    g.dSdm = Mat::Zero(e * e, d);
    g.dSds = Mat::Zero(e * e, d * d);
    g.dCdm = Mat::Zero(d * e, d);
    g.dCds = Mat::Zero(d * e, d * d);
  }

  std::vector<TermState> state(nTerms);
  for (std::size_t t = 0; t < nTerms; ++t) {
    const SinusoidTerm& term = terms[t];
    const Index v = term.variable;
    const double f = term.frequency;
    const double mean = f * m(v);
    const double decay = std::exp(-0.5 * f * f * s(v, v));
    state[t] = {mean, decay, shiftedSinCos(mean, term.quarterTurns)};

    const double amp = term.amplitude * decay;
    const double sinPart = amp * state[t].shifted.sin;  // contribution to E[y_k]
    const double cosPart = amp * state[t].shifted.cos;
    const Index k = term.output;
    const Index vv = vecIndex(v, v, d);
    const Index kc = vecIndex(v, k, d);  // entry C(v, k)
    g.M(k) += sinPart;
    g.C(v, k) += f * cosPart;
    if (derivatives) {
      g.dMdm(k, v) += f * cosPart;
      g.dMds(k, vv) -= 0.5 * f * f * sinPart;
      g.dCdm(kc, v) -= f * f * sinPart;
      g.dCds(kc, vv) -= 0.5 * f * f * f * cosPart;
    }
  }

  for (std::size_t t = 0; t < nTerms; ++t) {
    const SinusoidTerm& ta = terms[t];
    for (std::size_t r = t; r < nTerms; ++r) {
      const SinusoidTerm& tb = terms[r];
      const Index a = ta.variable;
      const Index b = tb.variable;
      const double fa = ta.frequency;
      const double fb = tb.frequency;
      const double c = fa * fb * s(a, b);
      const double w0 = 0.5 * ta.amplitude * tb.amplitude;
      // weight = w0 exp(-(fa^2 s_aa + fb^2 s_bb) / 2), the product of the two decays.
      const double logDecay = -0.5 * (fa * fa * s(a, a) + fb * fb * s(b, b));
      const double weight = w0 * std::exp(logDecay);
      const SinCos minus =
          shiftedSinCos(state[t].mean - state[r].mean, ta.quarterTurns - tb.quarterTurns);
      const SinCos plus =
          shiftedSinCos(state[t].mean + state[r].mean, ta.quarterTurns + tb.quarterTurns);
      // weight (e^{+-c} - 1): by expm1 where |c| is small (no cancellation), else by one
      // exponential of the sum of exponents, which stays <= 0 since |c| <= (fa^2 s_aa +
      // fb^2 s_bb) / 2: wide distributions would otherwise multiply a decay that underflows to
      // 0 by an e^c that overflows.
      const double ewPlus = w0 * std::exp(logDecay + c);   // weight e^c
      const double ewMinus = w0 * std::exp(logDecay - c);  // weight e^-c
      const bool small = std::abs(c) <= 1.0;
      const double wem = small ? weight * std::expm1(c) : ewPlus - weight;
      const double wep = small ? weight * std::expm1(-c) : ewMinus - weight;
      const double cov = wem * minus.cos - wep * plus.cos;

      const Index k = ta.output;
      const Index l = tb.output;
      const Index aa = vecIndex(a, a, d);
      const Index bb = vecIndex(b, b, d);
      const Index ab = vecIndex(a, b, d);
      const Index ba = vecIndex(b, a, d);
      const double dma = fa * (-wem * minus.sin + wep * plus.sin);
      const double dmb = fb * (wem * minus.sin + wep * plus.sin);
      const double dc = 0.5 * fa * fb * (ewPlus * minus.cos + ewMinus * plus.cos);

      // Adds `times` copies of this pair's covariance (and its derivatives) to S(i, j).
      const auto add = [&](Index i, Index j, double times) {
        g.S(i, j) += times * cov;
        if (!derivatives) return;
        const Index row = vecIndex(i, j, e);
        g.dSdm(row, a) += times * dma;
        g.dSdm(row, b) += times * dmb;
        g.dSds(row, aa) -= times * 0.5 * fa * fa * cov;
        g.dSds(row, bb) -= times * 0.5 * fb * fb * cov;
        g.dSds(row, ab) += times * dc;
        g.dSds(row, ba) += times * dc;
      };
      if (r == t) {
        add(k, k, 1.0);  // a term with itself: its variance, on the diagonal
      } else if (k == l) {
        add(k, k, 2.0);  // two terms of one output: the cross term of the sum's variance
      } else {
        add(k, l, 1.0);
        add(l, k, 1.0);
      }
    }
  }
  return g;
}

void requireIndicesInRange(const std::vector<Index>& indices, Index dim, const char* what) {
  for (const Index i : indices) {
    if (i < 0 || i >= dim) {
      std::ostringstream o;
      o << what << ": index " << i << " out of range for a " << dim << "-dimensional input";
      throw InvalidArgument(o.str());
    }
  }
}

Vec expandScale(const Vec& scale, std::size_t count, const char* what) {
  const auto n = static_cast<Index>(count);
  if (scale.size() == 0) return Vec::Ones(n);
  requireFinite(scale, what);
  if (scale.size() == 1) return Vec::Constant(n, scale(0));
  requireVectorSize(scale, n, what);
  return scale;
}

}  // namespace pilco::detail
