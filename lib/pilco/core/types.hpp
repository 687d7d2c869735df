#pragma once
// Basic numeric types shared by every module.
#include <Eigen/Dense>

namespace pilco {

using Index = Eigen::Index;
using Vec = Eigen::VectorXd;
using RowVec = Eigen::RowVectorXd;
using Mat = Eigen::MatrixXd;

}  // namespace pilco
