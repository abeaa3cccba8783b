#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/quality/seedbed_indices.hpp"

using namespace agri_machine_stack::quality;

TEST(SeedbedIndices, StrawCleaningAveragesBins) {
  size_t used = 0;
  // Bins: 1 - 2/10 = 0.8, 1 - 1/4 = 0.75, a bin with no straw before is skipped.
  EXPECT_NEAR(strawCleaningRate({10, 4, 0}, {2, 1, 0}, &used), 77.5, 1e-12);
  EXPECT_EQ(used, 2u);
  EXPECT_THROW(strawCleaningRate({0, 0}, {0, 0}), QualityError);
  EXPECT_THROW(strawCleaningRate({1}, {1, 2}), QualityError);
}

TEST(SeedbedIndices, FlatnessUsesEachLinesHighestPoint) {
  // Line 1 heights 0.10, 0.08 -> h = 0, 0.02; line 2 heights 0.50, 0.47 -> h = 0, 0.03.
  // hbar = 0.0125; squares 0.00015625, 0.00005625, 0.00015625, 0.00030625 = 0.000675;
  // S = sqrt(0.000675 / 3) = 0.015 m. (The plain sd of all heights would be ~0.23 m.)
  EXPECT_NEAR(seedbedFlatness({{0.10, 0.08}, {0.50, 0.47}}), 0.015, 1e-12);
  EXPECT_THROW(seedbedFlatness({{0.1}}), QualityError);
  EXPECT_THROW(seedbedFlatness({{}}), QualityError);
}

TEST(SeedbedIndices, OtherIndicesByHand) {
  EXPECT_NEAR(strawBurialRate(200, 30), 85.0, 1e-12);
  EXPECT_NEAR(surfaceSoilBurialRate(9.17, 10.0), 91.7, 1e-12);
  EXPECT_NEAR(soilBreakageRate({0.01, 0.02, 0.03, 0.05}, {1, 2, 3, 4}), 30.0, 1e-12);
  // Depths 0.20, 0.22, 0.24: mean 0.22, sd 0.02 -> U = (1 - 0.02/0.22) 100 = 90.909 %.
  EXPECT_NEAR(depthStability({0.20, 0.22, 0.24}), 100 * (1 - 0.02 / 0.22), 1e-9);
  // Samples 1..5: mean 3, sqrt(10/4) = 1.5811 -> 47.296 %.
  EXPECT_NEAR(mulchUniformity({1, 2, 3, 4, 5}), 100 * (1 - std::sqrt(2.5) / 3), 1e-9);
  // M = 100 N m at 625 r/min, F = 1000 N at 9.9 km/h: 6.545 + 2.75 = 9.295 kW.
  EXPECT_NEAR(equivalentPower({100, 100, 100}, 625, {1000, 1000, 1000}, 9.9), 9.2945, 1e-4);
  // Unequal samples are averaged: (50 N m, 0 N) and (150 N m, 2000 N) at the same speeds give
  // (3.2723 + 0) and (9.8168 + 5.5) kW: mean 9.2945 kW.
  EXPECT_NEAR(equivalentPower({50, 150}, 625, {0, 2000}, 9.9), 9.2945, 1e-4);
  const auto b = bandStats({0.03, 0.04, 0.05, 0.06}, 0.03, 0.05);
  EXPECT_NEAR(b.pass_rate, 75.0, 1e-12);
  EXPECT_NEAR(b.mean, 0.045, 1e-12);
  EXPECT_THROW(depthStability({0.2}), QualityError);
  EXPECT_THROW(soilBreakageRate({0.01}, {0.0}), QualityError);
  EXPECT_THROW(bandStats({1.0}, 2.0, 1.0), QualityError);
}
