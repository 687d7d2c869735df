#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "pilco/sweep/run_statistics.hpp"

using namespace pilco;
using Catch::Matchers::WithinAbs;

TEST_CASE("the Wilson interval matches its published values", "[sweep][statistics]") {
  // 9 of 10: 59.6% to 98.2% (Wilson 1927; e.g. Brown, Cai and DasGupta 2001, table values).
  auto [low, high] = wilsonInterval(9, 10);
  CHECK_THAT(low, WithinAbs(0.5958499732047615, 1e-12));
  CHECK_THAT(high, WithinAbs(0.9821237869049271, 1e-12));
  std::tie(low, high) = wilsonInterval(0, 2);
  CHECK(low == 0.0);
  CHECK_THAT(high, WithinAbs(0.6576197724933469, 1e-12));
  std::tie(low, high) = wilsonInterval(2, 2);
  CHECK_THAT(low, WithinAbs(0.34238022750665303, 1e-12));
  CHECK(high == 1.0);
  std::tie(low, high) = wilsonInterval(3, 7);
  CHECK_THAT(low, WithinAbs(0.15821985525146975, 1e-12));
  CHECK_THAT(high, WithinAbs(0.7495416354723428, 1e-12));
  std::tie(low, high) = wilsonInterval(0, 0);  // nothing known
  CHECK((low == 0.0 && high == 1.0));
}

TEST_CASE("quartiles interpolate between order statistics (R type 7) and skip missing values", "[sweep][statistics]") {
  const Spread s = spreadOf({10, 1, 3, 2, 4});
  CHECK(s.median == 3.0);
  CHECK(s.lower == 2.0);
  CHECK(s.upper == 4.0);
  CHECK(quantile({1, 2}, 0.25) == 1.25);
  CHECK(quantile({5}, 0.75) == 5.0);
  CHECK(quantile({1, std::nan(""), 3}, 0.5) == 2.0);
  CHECK(std::isnan(quantile({}, 0.5)));
}

TEST_CASE("runs are summarised per configuration; a run still going is not a failure", "[sweep][statistics]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto run = [&](std::string config, bool finished, std::optional<Index> first, double interaction, double wall,
                 double cost) {
    RunOutcome r;
    r.configuration = std::move(config);
    r.finished = finished;
    r.firstSolved = first;
    r.interactionSeconds = interaction;
    r.wallSeconds = wall;
    r.finalRealCost = cost;
    return r;
  };
  const std::vector<RunOutcome> runs{run("a", true, 2, 6.0, 10, 1.0), run("b", true, std::nullopt, nan, 20, 30.0),
                                     run("a", true, 4, 12.0, 30, 2.0), run("a", false, std::nullopt, nan, 5, 40.0),
                                     run("a", true, std::nullopt, nan, 40, 25.0)};
  const auto s = summarise(runs);
  REQUIRE(s.size() == 2);
  CHECK(s[0].configuration == "a");
  CHECK(s[0].runs == 4);
  CHECK(s[0].counted == 3);  // the unfinished, unsolved run is not counted
  CHECK(s[0].solved == 2);
  CHECK_THAT(s[0].successRate, WithinAbs(2.0 / 3.0, 1e-15));
  CHECK(s[0].firstSolved.median == 3.0);
  CHECK(s[0].interactionSeconds.median == 9.0);
  CHECK(s[0].wallSeconds.median == 20.0);  // over all four runs: 5, 10, 30, 40
  CHECK(s[1].configuration == "b");
  CHECK(s[1].solved == 0);
  CHECK(std::isnan(s[1].firstSolved.median));
  const std::string csv = summaryCsv(s);
  CHECK(csv.starts_with("configuration,runs,counted,solved,success_rate,"));
  CHECK(csv.find("\nb,1,1,0,0,0,") != std::string::npos);
  CHECK(csv.find("\na,4,3,2,") != std::string::npos);
}
