#include "pilco/core/vectorize.hpp"

namespace pilco {

void symmetrizeColumns(Mat& d, Index dim) {
  for (Index j = 0; j < dim; ++j) {
    for (Index i = j + 1; i < dim; ++i) {
      const Index a = vecIndex(i, j, dim);
      const Index b = vecIndex(j, i, dim);
      const Vec avg = 0.5 * (d.col(a) + d.col(b));
      d.col(a) = avg;
      d.col(b) = avg;
    }
  }
}

void symmetrizeRows(Mat& d, Index dim) {
  for (Index j = 0; j < dim; ++j) {
    for (Index i = j + 1; i < dim; ++i) {
      const Index a = vecIndex(i, j, dim);
      const Index b = vecIndex(j, i, dim);
      const RowVec avg = 0.5 * (d.row(a) + d.row(b));
      d.row(a) = avg;
      d.row(b) = avg;
    }
  }
}

std::vector<Index> blockVecIndices(const std::vector<Index>& rows, const std::vector<Index>& cols,
                                   Index dim) {
  std::vector<Index> out;
  out.reserve(rows.size() * cols.size());
  for (Index j : cols) {
    for (Index i : rows) out.push_back(vecIndex(i, j, dim));
  }
  return out;
}

}  // namespace pilco
