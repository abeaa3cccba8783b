#include "agri_machine_stack/planter/seed_meter.hpp"

#include <cmath>
#include <string>

namespace agri_machine_stack {
namespace planter {
namespace {
double wheelTravelMm(const MeterDrive& d) {
  if (!(d.gauge_wheel_diameter_mm > 0.0) || !(d.slip > -1.0) || d.cells < 1) {
    throw PlanterError("meter drive needs Dx > 0, slip > -1 and at least one cell");
  }
  return M_PI * d.gauge_wheel_diameter_mm * (1.0 + d.slip);
}
}  // namespace

double spacingFromRatio(const MeterDrive& d, double ratio) {
  if (!(ratio > 0.0) || !std::isfinite(ratio)) {
    throw PlanterError("drive ratio must be > 0, got " + std::to_string(ratio));
  }
  return wheelTravelMm(d) / (d.cells * ratio);
}

double ratioFromSpacing(const MeterDrive& d, double spacing_mm) {
  if (!(spacing_mm > 0.0) || !std::isfinite(spacing_mm)) {
    throw PlanterError("spacing must be > 0 mm, got " + std::to_string(spacing_mm));
  }
  return wheelTravelMm(d) / (d.cells * spacing_mm);
}

double fertilizerPerRevolution(const FlutedRoll& r) {
  if (!(r.bulk_density_g_per_l > 0) || !(r.length_cm > 0) || r.flutes < 1) {
    throw PlanterError("fluted roll needs bulk density > 0, length > 0 and flutes >= 1");
  }
  return r.bulk_density_g_per_l * r.length_cm *
         (r.fill_coefficient * r.flutes * r.flute_area_cm2 +
          M_PI * r.drag_coefficient *
              (r.drag_layer_cm * r.drag_layer_cm + r.roll_diameter_cm * r.drag_layer_cm)) /
         1000.0;
}

double soybeanFertilizerRate(double q, double i_f, const MeterDrive& d, const Layout& l) {
  return 8e7 * q * i_f / (wheelTravelMm(d) * (6 * l.b1_mm + 2 * l.b2_mm + l.b3_mm));
}

double cornFertilizerRate(double q, double i_f, const MeterDrive& d, const Layout& l) {
  return 4e7 * q * i_f / (wheelTravelMm(d) * (3 * l.b1_mm + 2 * l.b2_mm + l.b3_mm));
}

double meterRevolutionsPerMetre(const MeterDrive& d, double ratio) {
  return ratio / (wheelTravelMm(d) / 1000.0);
}

}  // namespace planter
}  // namespace agri_machine_stack
