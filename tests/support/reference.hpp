#pragma once
// Reader for the reference vectors in tests/data/reference (JSON, read with yaml-cpp, which
// parses JSON as YAML). See tests/data/reference/README.md for the encoding: column vectors
// are flat lists, other matrices are lists of rows, 3-D arrays are lists over the last index,
// and index sets are 1-based.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco::test {

/// Parse one file of the reference directory; returns the root node.
YAML::Node loadReference(const std::string& file);

/// The case list of a reference file.
std::vector<YAML::Node> referenceCases(const std::string& file);

/// A number, accepting the strings "Inf", "-Inf" and "NaN".
double number(const YAML::Node& n);

/// A matrix: a number is 1 x 1, a flat list is a column, a list of rows is a matrix.
Mat matrix(const YAML::Node& n);

/// A column vector (a number, a flat list, or a 1 x n / n x 1 matrix).
Vec vector(const YAML::Node& n);

/// A 3-D array a x b x c, encoded as a list over the last index: returns c matrices.
/// A plain matrix (trailing singleton dropped) gives one.
std::vector<Mat> pages(const YAML::Node& n);

/// A 1-based index set (number or list, possibly nested) as 0-based indices.
std::vector<Index> indices(const YAML::Node& n);

/// Compare entrywise: |a - e| <= max(rel * |e|, abs). Reports the worst entry on failure.
void requireClose(const Mat& actual, const Mat& expected, double rel, double abs,
                  const std::string& what);

/// Average columns (i, j) and (j, i) of a numel x D^2 block: the symmetric form that all pilco
/// blocks return (see gaussian_map.hpp).
Mat symmetricColumns(const Mat& d, Index dim);

}  // namespace pilco::test
