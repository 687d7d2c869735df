// Every cost rejects bad states and bad construction arguments with InvalidArgument, and a
// state covariance that lost definiteness with NumericalError.
#include <catch2/catch.hpp>

#include <limits>
#include <memory>
#include <numbers>

#include "pilco/core/error.hpp"
#include "pilco/cost/basic_costs.hpp"
#include "pilco/cost/distance_cost.hpp"

using namespace pilco;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// One cost of each kind, all on a 2-D state except the 1-D hinge.
std::vector<std::shared_ptr<const Cost>> twoDimensionalCosts() {
  const Vec z = (Vec(2) << 0.1, 0.2).finished();
  return {std::make_shared<SaturatingCost>(Mat::Identity(2, 2), z),
          std::make_shared<QuadraticCost>(Mat::Identity(2, 2), z),
          std::make_shared<LinearCost>(Vec::Ones(2), z),
          std::make_shared<DistanceCost>((Vec(2) << 0.0, std::numbers::pi).finished(),
                                         std::vector<Index>{1}, DistanceCost::pendulumQ(1.0),
                                         std::vector<double>{0.5})};
}

}  // namespace

TEST_CASE("costs reject invalid states", "[cost][invalid]") {
  const Vec m = (Vec(2) << 0.3, -0.1).finished();
  const Mat s = (Mat(2, 2) << 0.5, 0.1, 0.1, 0.4).finished();
  for (const auto& cost : twoDimensionalCosts()) {
    REQUIRE_NOTHROW(cost->evaluate(m, s, Derivatives::Input));
    CHECK_THROWS_AS(cost->evaluate(Vec::Zero(3), Mat::Identity(3, 3)), InvalidArgument);
    CHECK_THROWS_AS(cost->evaluate(m, Mat::Identity(3, 3)), InvalidArgument);
    CHECK_THROWS_AS(cost->evaluate((Vec(2) << kNan, 0.0).finished(), s), InvalidArgument);
    CHECK_THROWS_AS(cost->evaluate(m, (Mat(2, 2) << 0.5, kNan, kNan, 0.4).finished()),
                    InvalidArgument);
    CHECK_THROWS_AS(cost->evaluate(m, (Mat(2, 2) << 0.5, 0.3, 0.1, 0.4).finished()),
                    InvalidArgument);  // not symmetric
    CHECK_THROWS_AS(cost->evaluate(m, (Mat(2, 2) << 0.1, 0.5, 0.5, 0.1).finished()),
                    NumericalError);  // lost positive definiteness
    CHECK_THROWS_AS(cost->pointCost(Vec::Zero(1)), InvalidArgument);
    CHECK_THROWS_AS(cost->pointCost((Vec(2) << 0.0, kInf).finished()), InvalidArgument);
  }
  const HingeCost hinge(1.0, -1.0, 1.0);
  CHECK_THROWS_AS(hinge.evaluate(m, s), InvalidArgument);
  CHECK_THROWS_AS(hinge.evaluate(Vec::Constant(1, 0.0), Mat::Constant(1, 1, -0.1)), NumericalError);
  CHECK_THROWS_AS(hinge.evaluate(Vec::Constant(1, kNan), Mat::Constant(1, 1, 0.1)), InvalidArgument);
  CHECK_THROWS_AS(hinge.dLdb(0.0, -1.0), InvalidArgument);
  CHECK_THROWS_AS(hinge.dLdb(kNan, 1.0), InvalidArgument);
}

TEST_CASE("costs reject invalid construction arguments", "[cost][invalid]") {
  const Vec z = (Vec(2) << 0.1, 0.2).finished();
  // SaturatingCost: W must match z, be finite, symmetric and positive semi-definite.
  CHECK_THROWS_AS(SaturatingCost(Mat::Identity(3, 3), z), InvalidArgument);
  CHECK_THROWS_AS(SaturatingCost((Mat(2, 2) << 1.0, 0.5, 0.0, 1.0).finished(), z), InvalidArgument);
  CHECK_THROWS_AS(SaturatingCost((Mat(2, 2) << 1.0, 0.0, 0.0, -1.0).finished(), z), InvalidArgument);
  CHECK_THROWS_AS(SaturatingCost(Mat::Identity(2, 2), (Vec(2) << kNan, 0.0).finished()),
                  InvalidArgument);
  // QuadraticCost: any square finite W of the right size.
  CHECK_NOTHROW(QuadraticCost((Mat(2, 2) << 1.0, 0.5, 0.0, -1.0).finished(), z));
  CHECK_THROWS_AS(QuadraticCost(Mat::Identity(2, 3), z), InvalidArgument);
  CHECK_THROWS_AS(QuadraticCost((Mat(2, 2) << 1.0, kNan, 0.0, 1.0).finished(), z), InvalidArgument);
  // HingeCost: lower <= upper, no NaN, finite slope.
  CHECK_NOTHROW(HingeCost(1.0, -kInf, kInf));
  CHECK_THROWS_AS(HingeCost(1.0, 1.0, -1.0), InvalidArgument);
  CHECK_THROWS_AS(HingeCost(1.0, kNan, 1.0), InvalidArgument);
  CHECK_THROWS_AS(HingeCost(1.0, kInf, kInf), InvalidArgument);
  CHECK_THROWS_AS(HingeCost(kInf, 0.0, 1.0), InvalidArgument);
  // LinearCost: a and b of one size.
  CHECK_THROWS_AS(LinearCost(Vec::Ones(2), Vec::Ones(3)), InvalidArgument);
  CHECK_THROWS_AS(LinearCost((Vec(2) << kNan, 1.0).finished(), z), InvalidArgument);
  // DistanceCost: angles in range, Q of size D + 2 * angles and PSD, positive widths.
  const Vec t = (Vec(2) << 0.0, 3.0).finished();
  const Mat q = DistanceCost::pendulumQ(1.0);
  CHECK_THROWS_AS(DistanceCost(t, {2}, q, {0.5}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost(t, {1}, Mat::Identity(3, 3), {0.5}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost(t, {1}, -q, {0.5}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost(t, {1}, q, {}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost(t, {1}, q, {0.5, 0.0}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost(t, {1}, q, {0.5}, kNan), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost((Vec(2) << kNan, 0.0).finished(), {1}, q, {0.5}), InvalidArgument);
}
