#include "pilco/moments/trig.hpp"

#include "pilco/core/check.hpp"
#include "pilco/moments/sinusoids.hpp"

namespace pilco {

GaussianMap trigAugment(const Vec& m, const Mat& sIn, const std::vector<Index>& angles,
                        const Vec& scale, Derivatives derivs) {
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "trigAugment input", repaired);
  detail::requireIndicesInRange(angles, m.size(), "trigAugment angles");
  const Vec e = detail::expandScale(scale, angles.size(), "trigAugment scale");

  std::vector<detail::SinusoidTerm> terms;
  terms.reserve(2 * angles.size());
  for (std::size_t k = 0; k < angles.size(); ++k) {
    const auto out = static_cast<Index>(2 * k);
    const double amp = e(static_cast<Index>(k));
    terms.push_back({out, angles[k], 1.0, amp, 0});      // e sin x
    terms.push_back({out + 1, angles[k], 1.0, amp, 1});  // e cos x = e sin(x + pi/2)
  }
  return detail::sinusoidMoments(m, s, terms, static_cast<Index>(terms.size()),
                                 derivs != Derivatives::None);
}

GaussianMap sineMoments(const Vec& m, const Mat& sIn, const std::vector<Index>& indices,
                        const Vec& scale, Derivatives derivs) {
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "sineMoments input", repaired);
  detail::requireIndicesInRange(indices, m.size(), "sineMoments indices");
  const Vec e = detail::expandScale(scale, indices.size(), "sineMoments scale");

  std::vector<detail::SinusoidTerm> terms;
  terms.reserve(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    terms.push_back({static_cast<Index>(k), indices[k], 1.0, e(static_cast<Index>(k)), 0});
  }
  return detail::sinusoidMoments(m, s, terms, static_cast<Index>(terms.size()),
                                 derivs != Derivatives::None);
}

}  // namespace pilco
