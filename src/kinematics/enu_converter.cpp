#include "agri_machine_stack/kinematics/enu_converter.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace agri_machine_stack {
namespace kinematics {
namespace {
void checkLatLon(double lat, double lon, const std::string& what) {
  if (!std::isfinite(lat) || lat < -90.0 || lat > 90.0) {
    throw std::invalid_argument(what + " latitude " + std::to_string(lat) +
                                " deg is outside [-90, 90]");
  }
  if (!std::isfinite(lon) || lon < -180.0 || lon > 180.0) {
    throw std::invalid_argument(what + " longitude " + std::to_string(lon) +
                                " deg is outside [-180, 180]");
  }
}
}  // namespace

EnuConverter::EnuConverter(double lat, double lon, double alt) {
  checkLatLon(lat, lon, "datum");
  if (!std::isfinite(alt)) throw std::invalid_argument("datum altitude is not finite");
  lc_ = std::make_unique<GeographicLib::LocalCartesian>(lat, lon, alt);
}

EnuConverter::~EnuConverter() = default;

Eigen::Vector3d EnuConverter::toEnu(double lat, double lon, double alt) const {
  checkLatLon(lat, lon, "fix");
  if (!std::isfinite(alt)) alt = 0.0;
  double x = 0, y = 0, z = 0;
  lc_->Forward(lat, lon, alt, x, y, z);
  return Eigen::Vector3d(x, y, z);
}

}  // namespace kinematics
}  // namespace agri_machine_stack
