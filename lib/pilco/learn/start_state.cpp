#include "pilco/learn/start_state.hpp"

#include <cmath>
#include <vector>

namespace pilco {

namespace {

/// The full state (ODE states, then augmented variables) at ODE state z, restricted to the
/// predicted variables.
Vec predictedAt(const Scenario& sc, const Vec& z) {
  const Vec augmented = sc.dynamics->augment(z);
  const auto nOde = z.size();
  Vec x(static_cast<Index>(sc.predictedInFull.size()));
  for (std::size_t i = 0; i < sc.predictedInFull.size(); ++i) {
    const Index k = sc.predictedInFull[i];
    x(static_cast<Index>(i)) = k < nOde ? z(k) : augmented(k - nOde);
  }
  return x;
}

bool predictsAugmented(const Scenario& sc) {
  const auto nOde = static_cast<Index>(sc.odeStates.size());
  for (const Index k : sc.predictedInFull)
    if (k >= nOde) return true;
  return false;
}

/// Mean and covariance of the predicted variables when z ~ N(mean, diag(std^2)).
void moments(const Scenario& sc, const Vec& mean, Vec& m, Mat& s) {
  const auto D = static_cast<Index>(sc.predictedInFull.size());
  if (!predictsAugmented(sc)) {
    m = predictedAt(sc, mean);
    s = Mat::Zero(D, D);
    for (Index i = 0; i < D; ++i) {
      const double sd = sc.startStd(sc.predictedInFull[static_cast<std::size_t>(i)]);
      s(i, i) = sd * sd;
    }
    return;
  }
  std::vector<Index> spread;
  for (Index i = 0; i < sc.startStd.size(); ++i)
    if (sc.startStd(i) > 0) spread.push_back(i);
  m = predictedAt(sc, mean);
  s = Mat::Zero(D, D);
  if (spread.empty()) return;
  const double n = static_cast<double>(spread.size());
  const double radius = std::sqrt(n);
  std::vector<Vec> points;
  for (const Index i : spread) {
    for (const double sign : {1.0, -1.0}) {
      Vec z = mean;
      z(i) += sign * radius * sc.startStd(i);
      points.push_back(predictedAt(sc, z));
    }
  }
  m.setZero();
  for (const Vec& p : points) m += p;
  m /= static_cast<double>(points.size());
  for (const Vec& p : points) s += (p - m) * (p - m).transpose();
  s /= static_cast<double>(points.size());
  s = 0.5 * (s + s.transpose());
}

}  // namespace

StartDistribution predictionStart(const Scenario& scenario) {
  const auto D = static_cast<Index>(scenario.predictedInFull.size());
  const auto K = static_cast<Index>(1 + scenario.extraStartMeans.size());
  StartDistribution start;
  start.means.resize(D, K);
  Vec m;
  Mat s;
  moments(scenario, scenario.startMean, m, s);
  start.means.col(0) = m;
  start.covariance = s;
  for (Index k = 1; k < K; ++k) {
    moments(scenario, scenario.extraStartMeans[static_cast<std::size_t>(k - 1)], m, s);
    start.means.col(k) = m;
  }
  return start;
}

}  // namespace pilco
