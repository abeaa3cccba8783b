#include <gtest/gtest.h>

#include "agri_machine_stack/kinematics/enu_converter.hpp"

using agri_machine_stack::kinematics::EnuConverter;

TEST(EnuConverter, SmallOffsetsNearTheDatum) {
  // Nanjing, 32.0 N 118.8 E. One arc-second of latitude is about 30.8 m there; one of
  // longitude about 30.9 * cos(32 deg) = 26.2 m (WGS-84 radii of curvature).
  EnuConverter c(32.0, 118.8, 10.0);
  const auto n = c.toEnu(32.0 + 1.0 / 3600, 118.8, 10.0);
  EXPECT_NEAR(n.x(), 0.0, 1e-6);
  EXPECT_NEAR(n.y(), 30.82, 0.02);
  const auto e = c.toEnu(32.0, 118.8 + 1.0 / 3600, 10.0);
  EXPECT_NEAR(e.x(), 26.24, 0.02);
  EXPECT_NEAR(e.y(), 0.0, 1e-3);
  EXPECT_NEAR(c.toEnu(32.0, 118.8, 10.0).norm(), 0.0, 1e-9);
}

TEST(EnuConverter, RejectsOutOfRange) {
  EXPECT_THROW(EnuConverter(91.0, 0.0, 0.0), std::invalid_argument);
  EnuConverter c(0.0, 0.0, 0.0);
  EXPECT_THROW(c.toEnu(0.0, 200.0, 0.0), std::invalid_argument);
  EXPECT_THROW(c.toEnu(std::nan(""), 0.0, 0.0), std::invalid_argument);
}
