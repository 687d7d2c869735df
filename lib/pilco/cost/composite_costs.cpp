#include "pilco/cost/composite_costs.hpp"

#include <cmath>
#include <string>

#include "pilco/core/error.hpp"

namespace pilco {
namespace {

/// A 1 x d^2 row (column-major vec of a d x d matrix) of the selected variables, scattered
/// into a 1 x D^2 row.
RowVec scatterSquare(const RowVec& small, const std::vector<Index>& idx, Index D) {
  const auto d = static_cast<Index>(idx.size());
  RowVec big = RowVec::Zero(D * D);
  for (Index j = 0; j < d; ++j)
    for (Index i = 0; i < d; ++i) big(idx[static_cast<std::size_t>(j)] * D + idx[static_cast<std::size_t>(i)]) = small(j * d + i);
  return big;
}

RowVec scatterRow(const RowVec& small, const std::vector<Index>& idx, Index D) {
  RowVec big = RowVec::Zero(D);
  for (std::size_t k = 0; k < idx.size(); ++k) big(idx[k]) = small(static_cast<Index>(k));
  return big;
}

}  // namespace

SelectedCost::SelectedCost(std::shared_ptr<const Cost> inner, std::vector<Index> indices, Index dim)
    : inner_(std::move(inner)), indices_(std::move(indices)), dim_(dim) {
  if (!inner_) throw InvalidArgument("SelectedCost: no cost");
  if (static_cast<Index>(indices_.size()) != inner_->dim())
    throw InvalidArgument("SelectedCost: " + std::to_string(indices_.size()) + " indices for a cost of " +
                          std::to_string(inner_->dim()) + " variables");
  for (Index i : indices_)
    if (i < 0 || i >= dim_) throw InvalidArgument("SelectedCost: index " + std::to_string(i) + " out of range");
}

CostMoments SelectedCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  const auto d = static_cast<Index>(indices_.size());
  const Index D = dim_;
  Vec ms(d);
  Mat ss(d, d);
  for (Index i = 0; i < d; ++i) {
    ms(i) = m(indices_[static_cast<std::size_t>(i)]);
    for (Index j = 0; j < d; ++j)
      ss(i, j) = s(indices_[static_cast<std::size_t>(i)], indices_[static_cast<std::size_t>(j)]);
  }
  const CostMoments in = inner_->evaluate(ms, ss, derivs);
  CostMoments out;
  out.L = in.L;
  out.S = in.S;
  if (in.C.size() > 0) {
    out.C = Vec::Zero(D);
    for (Index k = 0; k < d; ++k) out.C(indices_[static_cast<std::size_t>(k)]) = in.C(k);
  }
  if (derivs == Derivatives::None) return out;
  out.dLdm = scatterRow(in.dLdm, indices_, D);
  out.dSdm = scatterRow(in.dSdm, indices_, D);
  out.dLds = scatterSquare(in.dLds, indices_, D);
  out.dSds = scatterSquare(in.dSds, indices_, D);
  if (in.C.size() > 0) {
    out.dCdm = Mat::Zero(D, D);
    out.dCds = Mat::Zero(D, D * D);
    for (Index r = 0; r < d; ++r) {
      const Index R = indices_[static_cast<std::size_t>(r)];
      out.dCdm.row(R) = scatterRow(in.dCdm.row(r), indices_, D);
      out.dCds.row(R) = scatterSquare(in.dCds.row(r), indices_, D);
    }
  }
  return out;
}

ExploringCost::ExploringCost(std::shared_ptr<const Cost> inner, double kappa)
    : inner_(std::move(inner)), kappa_(kappa) {
  if (!inner_) throw InvalidArgument("ExploringCost: no cost");
  if (!std::isfinite(kappa_)) throw InvalidArgument("ExploringCost: the exploration weight is not finite");
}

CostMoments ExploringCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  CostMoments c = inner_->evaluate(m, s, derivs);
  if (kappa_ == 0.0 || !(c.S > 1e-12)) return c;
  const double root = std::sqrt(c.S);
  c.L += kappa_ * root;
  if (derivs != Derivatives::None) {
    c.dLdm += kappa_ / (2 * root) * c.dSdm;
    c.dLds += kappa_ / (2 * root) * c.dSds;
  }
  return c;
}

}  // namespace pilco
