#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/doe/desirability.hpp"

using namespace agri_machine_stack::doe;

TEST(Desirability, IndividualFunctions) {
  ResponseGoal mx{"y", Goal::kMaximize, 60, 80, 0, 1, 1};
  EXPECT_EQ(desirability(mx, 55), 0.0);
  EXPECT_NEAR(desirability(mx, 75), 0.75, 1e-12);
  EXPECT_EQ(desirability(mx, 90), 1.0);
  ResponseGoal mn{"y", Goal::kMinimize, 8, 12, 0, 2, 1};
  EXPECT_NEAR(desirability(mn, 9), 0.5625, 1e-12);  // ((12 - 9) / 4)^2
  ResponseGoal tg{"y", Goal::kTarget, 0, 10, 4, 1, 1};
  EXPECT_NEAR(desirability(tg, 2), 0.5, 1e-12);
  EXPECT_NEAR(desirability(tg, 7), 0.5, 1e-12);
  ResponseGoal rg{"y", Goal::kInRange, 1, 2, 0, 1, 1};
  EXPECT_EQ(desirability(rg, 1.5), 1.0);
  EXPECT_EQ(desirability(rg, 2.5), 0.0);
}

TEST(Desirability, VrtTwoGoalOptimumOfEquations9And10) {
  // Spec 6 eq (11): about 1.09 m/s, 280 r/min, 7 cm straw, Y1 >= 81.5 %, Y2 <= 8.8 mm.
  auto y1 = [](const double* x) {
    return 79.52 - 4.60 * x[0] + 2.54 * x[1] - 1.99 * x[2] + 3.85 * x[0] * x[1] -
           5.77 * x[1] * x[2] - 4.50 * x[0] * x[0] - 3.72 * x[1] * x[1] - 3.77 * x[2] * x[2];
  };
  auto y2 = [](const double* x) {
    return 8.96 + 0.60 * x[0] - 0.33 * x[1] + 0.29 * x[2] + 0.61 * x[0] * x[1] +
           0.45 * x[0] * x[2] + 0.84 * x[0] * x[0] + 0.45 * x[1] * x[1] + 0.38 * x[2] * x[2];
  };
  // Goal limits: the observed ranges of Y1 (60.2..82.2) and Y2 (8.52..11.65).
  std::vector<ResponseGoal> g{{"Y1", Goal::kMaximize, 60.2, 82.2, 0, 1, 1},
                              {"Y2", Goal::kMinimize, 8.52, 11.65, 0, 1, 1}};
  const auto best = optimiseDesirability({y1, y2}, g, {-1, -1, -1}, {1, 1, 1}, OptimiseOptions{});
  ASSERT_FALSE(best.empty());
  const auto& o = best.front();
  const double speed = 1.2 + 0.3 * o.x[0], rpm = 240 + 60 * o.x[1], straw = 10 + 5 * o.x[2];
  EXPECT_NEAR(speed, 1.09, 0.03);
  EXPECT_NEAR(rpm, 280.0, 15.0);
  EXPECT_NEAR(straw, 7.0, 1.0);
  EXPECT_GE(o.responses[0], 81.5);
  EXPECT_LE(o.responses[1], 8.8);
  // The optimum is at least as desirable as the published point (1.09, 281.5, 6.89).
  const double pub[3] = {(1.09 - 1.2) / 0.3, (281.5 - 240) / 60, (6.89 - 10) / 5};
  const double d_pub = std::sqrt(desirability(g[0], y1(pub)) * desirability(g[1], y2(pub)));
  EXPECT_GE(o.desirability, d_pub - 1e-9);
  // Same seed, same answer.
  const auto again = optimiseDesirability({y1, y2}, g, {-1, -1, -1}, {1, 1, 1}, OptimiseOptions{});
  EXPECT_EQ(again.front().x, o.x);
}

TEST(Desirability, BadGoalsAndBoxes) {
  auto f = [](const double* x) { return x[0]; };
  std::vector<ResponseGoal> g{{"y", Goal::kMaximize, 1, 0, 0, 1, 1}};
  EXPECT_THROW(optimiseDesirability({f}, g, {0}, {1}, OptimiseOptions{}), DoeError);
  g[0].low = 0;
  g[0].high = 1;
  EXPECT_THROW(optimiseDesirability({f}, g, {1}, {0}, OptimiseOptions{}), DoeError);
  EXPECT_THROW(parseGoal("best"), DoeError);
}
