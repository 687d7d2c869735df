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

SumCost::SumCost(std::vector<std::shared_ptr<const Cost>> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) throw InvalidArgument("SumCost: no costs to add");
  for (const auto& p : parts_) {
    if (!p) throw InvalidArgument("SumCost: a cost is missing");
    if (p->dim() != parts_.front()->dim())
      throw InvalidArgument("SumCost: costs of " + std::to_string(parts_.front()->dim()) + " and " +
                            std::to_string(p->dim()) + " variables");
  }
}

CostMoments SumCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  const Index D = m.size();
  const bool d = derivs != Derivatives::None;
  std::vector<CostMoments> parts;
  parts.reserve(parts_.size());
  for (const auto& p : parts_) {
    parts.push_back(p->evaluate(m, s, derivs));
    if (parts.back().C.size() != D)
      throw InvalidArgument("SumCost: every part must provide s^-1 cov(x, c) (a distance cost does not)");
  }
  CostMoments out;
  out.C = Vec::Zero(D);
  if (d) {
    out.dLdm = out.dSdm = RowVec::Zero(D);
    out.dLds = out.dSds = RowVec::Zero(D * D);
    out.dCdm = Mat::Zero(D, D);
    out.dCds = Mat::Zero(D, D * D);
  }
  for (const CostMoments& p : parts) {
    out.L += p.L;
    out.S += p.S;
    out.C += p.C;
    if (!d) continue;
    out.dLdm += p.dLdm;
    out.dLds += p.dLds;
    out.dSdm += p.dSdm;
    out.dSds += p.dSds;
    out.dCdm += p.dCdm;
    out.dCds += p.dCds;
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (std::size_t j = i + 1; j < parts.size(); ++j) {
      const CostMoments& a = parts[i];
      const CostMoments& b = parts[j];
      const Vec sa = s * a.C;
      const Vec sb = s * b.C;
      out.S += 2 * a.C.dot(sb);
      if (!d) continue;
      out.dSdm += 2 * (sb.transpose() * a.dCdm + sa.transpose() * b.dCdm);
      const Mat outer = a.C * b.C.transpose() + b.C * a.C.transpose();  // symmetric convention: / 2
      out.dSds += 2 * (sb.transpose() * a.dCds + sa.transpose() * b.dCds) +
                  Eigen::Map<const RowVec>(outer.data(), D * D);
    }
  }
  return out;
}

}  // namespace pilco
