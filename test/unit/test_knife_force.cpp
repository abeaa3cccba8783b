// The analytic knife force of Lü et al. 2017 (CULT eqs 5-11): a hand calculation at the bottom of
// the stroke, the stroke's geometry, and the trends of the study's Fig. 8 at its working point
// (275 r/min, 0.75 m/s, a = 0.18 m, R = 0.227 m, z = 4, [sigma] = 166 kPa).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "agri_machine_stack/blades/knife_force.hpp"

using namespace agri_machine_stack::blades;

namespace {
double stressOnTheWayOut(KnifeParams p, double bend_deg, double depth_fraction) {
  p.bend_angle_deg = bend_deg;
  const double alpha =
      360.0 + std::asin((depth_fraction * p.depth - p.radius) / p.radius) * 180.0 / M_PI;
  return knifeForceAt(p, alpha).stress_pa;
}
}  // namespace

TEST(KnifeForce, HandCalculationAtTheBottomOfTheStroke) {
  const KnifeParams p;
  const double w = 275.0 * M_PI / 30.0;          // 28.798 rad/s
  const double s = 2.0 * M_PI * 0.75 / (w * 4);  // 0.040906 m: 0.75 m/s x 60 / (275 x 4)
  EXPECT_NEAR(advancePerCut(p), 0.75 * 60.0 / (275.0 * 4.0), 1e-12);
  const KnifeForce f = knifeForceAt(p, 270.0);
  // At the bottom vy = 0: the cut angle is 0 and sin(theta1 - 0) = sin 150 = 1/2.
  EXPECT_NEAR(f.vx, 0.75 - 0.227 * w, 1e-12);
  EXPECT_NEAR(f.vy, 0.0, 1e-12);
  EXPECT_NEAR(f.depth_m, 0.18, 1e-12);
  const double fr = 0.5 * 0.11125 * 1.0e4 * s * w * (2 * 0.227 * 0.07 - 0.07 * 0.07) * 0.5;
  EXPECT_NEAR(f.fr, fr, 1e-9);
  EXPECT_NEAR(fr, 8.8075, 1e-4);  // N: 0.5 x 0.11125 x 1e4 x 0.040909 x 28.798 x 0.026880 x 0.5
  const double lambda = 0.227 * w / 0.75;  // 8.716
  const double fp = 0.125 * 1500.0 * 0.18 * 0.11125 * s * w * w * std::pow(2 * 0.227 - 0.07, 2) /
                    (M_PI - M_PI / (4.0 * (1.0 + lambda)) - std::atan((0.227 - 0.18) / 0.227));
  EXPECT_NEAR(f.fp, fp, 1e-9);
  EXPECT_NEAR(fp, 6.5755, 1e-4);  // N
  // (8.8075 + 6.5755) N over the 70 x 1.5 mm edge: 146.5 kPa, under the heavy clay's 166 kPa:
  // at the bottom of the stroke this knife does not break the soil.
  EXPECT_NEAR(f.stress_pa, 1.46505e5, 1.0);
  EXPECT_FALSE(f.breaks);
}

TEST(KnifeForce, StrokeGeometry) {
  KnifeParams p;
  double entry = 0, exit = 0;
  knifeStroke(p, entry, exit);
  const double k = std::asin((0.227 - 0.18) / 0.227) * 180.0 / M_PI;  // 11.95 deg
  EXPECT_NEAR(entry, 180.0 + k, 1e-9);
  EXPECT_NEAR(exit, 360.0 - k, 1e-9);
  EXPECT_NEAR(knifeForceAt(p, entry).depth_m, 0.0, 1e-12);
  EXPECT_NEAR(knifeForceAt(p, exit).depth_m, 0.0, 1e-12);
  EXPECT_NEAR(knifeForceAt(p, exit).time_s, (exit - entry) * M_PI / 180.0 / (275.0 * M_PI / 30.0),
              1e-12);
  // Down-cut (upper sign): the tip runs backwards at the bottom; up-cut: forwards.
  EXPECT_LT(knifeForceAt(p, 270.0).vx, 0.0);
  p.sense = Sense::kUpCut;
  EXPECT_NEAR(knifeForceAt(p, 270.0).vx, 0.75 + 0.227 * 275.0 * M_PI / 30.0, 1e-12);
}

TEST(KnifeForce, StressGrowsWithTimeInTheSoil) {
  // Fig. 8: the stress grows while the knife is in the soil. With the down-cut sense the cut
  // angle arctan(vy/vx) runs from about -85 deg at entry to +85 deg at exit, so
  // sin(150 deg - angle) rises until the angle reaches 60 deg, on the way out.
  const KnifeParams p;
  const auto stroke = knifeForceOverStroke(p, 361);
  EXPECT_NEAR(stroke.front().cut_angle_deg, -84.7, 0.5);
  EXPECT_NEAR(stroke.back().cut_angle_deg, 84.7, 0.5);
  size_t rising = 0;
  while (rising + 1 < stroke.size() && stroke[rising + 1].stress_pa > stroke[rising].stress_pa)
    ++rising;
  EXPECT_NEAR(stroke[rising].cut_angle_deg, 60.0, 1.0);
  EXPECT_GT(static_cast<double>(rising) / stroke.size(),
            0.8);  // rising for over 80 % of the stroke
  EXPECT_GT(stroke.back().stress_pa, stroke[180].stress_pa);
  EXPECT_GT(stroke[180].stress_pa, stroke.front().stress_pa);
}

TEST(KnifeForce, BendAngleScanPeaksNear150Degrees) {
  // Read at half the working depth on the way out (where the knife lifts the slice free):
  // the cut angle there is 58.5 deg at the study's lambda = 8.7, so the stress peaks at a bend
  // angle of 148.5 deg; on a 5-degree scan, at 150.
  const KnifeParams p;
  double best = 0, best_th = 0;
  for (double th = 90; th <= 175; th += 5) {
    const double s = stressOnTheWayOut(p, th, 0.5);
    if (s > best) best = s, best_th = th;
  }
  EXPECT_DOUBLE_EQ(best_th, 150.0);
  EXPECT_GT(stressOnTheWayOut(p, 150, 0.5), stressOnTheWayOut(p, 120, 0.5));
  EXPECT_GT(stressOnTheWayOut(p, 150, 0.5), stressOnTheWayOut(p, 175, 0.5));
}

TEST(KnifeForce, EdgesOf5To11CmExceedTheShearStrength) {
  // With the chosen k_r, the peak stress over the stroke exceeds [sigma] = 166 kPa for the
  // study's edges of 0.05-0.11 m, and falls with the edge length (s1 grows with l faster
  // than Fr does), so a 0.20 m edge no longer breaks the heavy clay.
  KnifeParams p;
  double last = 1e300;
  for (double l : {0.05, 0.07, 0.09, 0.11, 0.20}) {
    p.edge_length = l;
    double peak = 0;
    for (const auto& f : knifeForceOverStroke(p, 181)) peak = std::max(peak, f.stress_pa);
    if (l <= 0.11) {
      EXPECT_GE(peak, 166.0e3) << l;
    } else {
      EXPECT_LT(peak, 166.0e3) << l;
    }
    EXPECT_LT(peak, last) << l;
    last = peak;
  }
}

TEST(KnifeForce, BadParameters) {
  KnifeParams p;
  p.depth = 0.5;  // deeper than the disc
  EXPECT_THROW(knifeForceAt(p, 270), std::invalid_argument);
  p = KnifeParams();
  p.rpm = 0;
  try {
    knifeForceAt(p, 270);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rpm"), std::string::npos);
  }
  p = KnifeParams();
  p.bend_angle_deg = 180;
  EXPECT_THROW(knifeForceAt(p, 270), std::invalid_argument);
  p = KnifeParams();
  p.k_r = std::nan("");
  EXPECT_THROW(knifeForceAt(p, 270), std::invalid_argument);
  EXPECT_THROW(knifeForceOverStroke(KnifeParams(), 1), std::invalid_argument);
}
