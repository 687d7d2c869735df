#include "pilco/moments/saturation.hpp"

#include <cmath>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/moments/sinusoids.hpp"

namespace pilco {

GaussianMap saturate(const Vec& m, const Mat& sIn, const std::vector<Index>& indices,
                     const Vec& maxU, Derivatives derivs) {
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "saturate input", repaired);
  detail::requireIndicesInRange(indices, m.size(), "saturate indices");
  if (maxU.size() == 0) throw InvalidArgument("saturate maxU must not be empty");
  const Vec e = detail::expandScale(maxU, indices.size(), "saturate maxU");

  std::vector<detail::SinusoidTerm> terms;
  terms.reserve(2 * indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const auto out = static_cast<Index>(k);
    const double u = e(out);
    terms.push_back({out, indices[k], 1.0, 9.0 * u / 8.0, 0});  // 9/8 maxU sin x
    terms.push_back({out, indices[k], 3.0, u / 8.0, 0});        // 1/8 maxU sin 3x
  }
  return detail::sinusoidMoments(m, s, terms, static_cast<Index>(indices.size()),
                                 derivs != Derivatives::None);
}

Vec saturatePoint(const Vec& x, const Vec& maxU) {
  requireFinite(x, "saturatePoint x");
  if (maxU.size() == 0) throw InvalidArgument("saturatePoint maxU must not be empty");
  const Vec e = detail::expandScale(maxU, static_cast<std::size_t>(x.size()), "saturatePoint maxU");
  Vec y(x.size());
  for (Index k = 0; k < x.size(); ++k) {
    y(k) = e(k) * (9.0 * std::sin(x(k)) + std::sin(3.0 * x(k))) / 8.0;
  }
  return y;
}

}  // namespace pilco
