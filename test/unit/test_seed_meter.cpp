// Spec 3: the meter drive ratio table (eq 9) and the fertilizer meter (eqs 10-12).
#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/planter/seed_meter.hpp"

using namespace agri_machine_stack::planter;

TEST(SeedMeter, SoybeanRatioTable) {
  const MeterDrive soy{540.0, 0.12, 33};
  const double table[][2] = {{0.55, 105}, {0.65, 89}, {0.85, 68}, {0.77, 75}, {0.89, 65},
                             {1.01, 57},  {0.76, 76}, {0.90, 64}, {1.04, 55}, {1.18, 49}};
  for (const auto& r : table) {
    EXPECT_EQ(std::round(spacingFromRatio(soy, r[0])), r[1]) << "i = " << r[0];
  }
  // The table prints 78 mm for i = 0.75; eq (9) gives 1900.04 / 24.75 = 76.77 mm (the table's
  // neighbours 0.76 -> 76 and 0.77 -> 75 confirm eq 9), so that entry is off by 1.2 mm.
  EXPECT_NEAR(spacingFromRatio(soy, 0.75), 78.0, 1.3);
  // Hand: pi 540 1.12 / (33 0.55) = 1900.0 / 18.15 = 104.69 mm.
  EXPECT_NEAR(spacingFromRatio(soy, 0.55), 104.69, 0.01);
  EXPECT_NEAR(ratioFromSpacing(soy, spacingFromRatio(soy, 0.85)), 0.85, 1e-12);
}

TEST(SeedMeter, CornRatioTable) {
  const MeterDrive corn{540.0, 0.12, 12};
  const double table[][2] = {{0.83, 191}, {0.99, 160}, {1.15, 138}, {1.32, 120},
                             {1.48, 107}, {1.65, 96},  {1.81, 87},  {1.98, 80}};
  for (const auto& r : table) {
    EXPECT_EQ(std::round(spacingFromRatio(corn, r[0])), r[1]) << "i = " << r[0];
  }
}

TEST(SeedMeter, FertilizerMeterReproducesSpec) {
  FlutedRoll soy;  // Z = 13, S = 0.4 cm^2
  FlutedRoll corn;
  corn.flutes = 6;
  corn.flute_area_cm2 = 4.1;
  // Hand: 720 * 6 * (0.7*13*0.4 + pi*0.5*(1 + 6.8)) / 1000 = 4.32 * 15.892 = 68.65 g/r.
  EXPECT_NEAR(fertilizerPerRevolution(soy), 68.7, 0.05);
  EXPECT_NEAR(fertilizerPerRevolution(corn), 127.3, 0.05);
  const MeterDrive d{540.0, 0.12, 1};
  const Layout l;
  EXPECT_NEAR(soybeanFertilizerRate(68.7, 1.12, d, l), 790.0, 0.5);
  EXPECT_NEAR(cornFertilizerRate(127.3, 1.12, d, l), 1035.0, 0.5);
}

TEST(SeedMeter, BadInput) {
  const MeterDrive soy{540.0, 0.12, 33};
  EXPECT_THROW(spacingFromRatio(soy, 0.0), PlanterError);
  EXPECT_THROW(ratioFromSpacing(soy, -5.0), PlanterError);
  EXPECT_THROW(spacingFromRatio(MeterDrive{540.0, 0.12, 0}, 1.0), PlanterError);
}
