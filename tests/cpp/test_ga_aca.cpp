// GA-ACA's handover: the GA's final population lays the colony's initial pheromone.
#include <gtest/gtest.h>

#include "acoga/algorithms/ga_aca.hpp"

using namespace acoga;

TEST(GaAca, TheGasDistinctPathsSplitOrEachLayQOverL) {
  const Grid g(3, 2);  // serials 1 2 3 bottom row: cells 0 1 2; top row 3 4 5
  const Problem problem(g, 0, 2, DiagonalRule::always);
  const Path straight{0, 1, 2}, over{0, 4, 2};  // lengths 2 and 2 sqrt 2
  const std::vector<Path> population{straight, over, straight};  // two distinct paths
  const double Q = 2.0, tau0 = 0.01, L2 = 2 * std::sqrt(2.0);
  for (GaSeeding seeding : {GaSeeding::split, GaSeeding::each}) {
    ops::PheromoneField tau(g.size(), {tau0, 1e-9, 100});
    algorithms::lay_pheromone(tau, problem, population, Q, seeding);
    const double k = seeding == GaSeeding::split ? 2 : 1;
    EXPECT_DOUBLE_EQ(tau.get(0, 0), tau0 + Q / (k * 2)) << "east from the start, on the straight path";
    EXPECT_DOUBLE_EQ(tau.get(0, 1), tau0 + Q / (k * L2)) << "north-east from the start, on the other";
    EXPECT_DOUBLE_EQ(tau.get(0, 2), tau0) << "north: on no path";
  }
}
