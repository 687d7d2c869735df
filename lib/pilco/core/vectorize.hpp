#pragma once
// Helpers for the column-major vectorisation convention of derivative blocks
// (see gaussian_map.hpp).
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

/// Position of entry (i, j) of a matrix with `rows` rows in its column-major vectorisation.
constexpr Index vecIndex(Index i, Index j, Index rows) { return i + j * rows; }

/// vec(A) as a column vector.
inline Vec vec(const Mat& a) { return Eigen::Map<const Vec>(a.data(), a.size()); }

/// Inverse of vec for an r x c matrix.
inline Mat unvec(const Vec& v, Index rows, Index cols) {
  return Eigen::Map<const Mat>(v.data(), rows, cols);
}

/// Replace columns (i, j) and (j, i) of a numel x D^2 derivative block by their average.
void symmetrizeColumns(Mat& d, Index dim);

/// Replace rows (a, b) and (b, a) of an E^2 x n derivative block by their average.
void symmetrizeRows(Mat& d, Index dim);

/// Symmetric part of a square matrix.
inline Mat symmetricPart(const Mat& a) { return 0.5 * (a + a.transpose()); }

/// Indices of vec(S(idx, idx)) inside vec(S) for a matrix with `dim` rows.
std::vector<Index> blockVecIndices(const std::vector<Index>& rows, const std::vector<Index>& cols,
                                   Index dim);

}  // namespace pilco
