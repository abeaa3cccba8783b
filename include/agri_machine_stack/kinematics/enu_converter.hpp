// WGS-84 geodetic fixes to a local ENU (x east, y north, z up) frame at a datum, through
// GeographicLib::LocalCartesian. ROS-free.
#pragma once

#include <Eigen/Core>
#include <memory>

namespace GeographicLib {
class LocalCartesian;
}

namespace agri_machine_stack {
namespace kinematics {

class EnuConverter {
 public:
  /// Throws std::invalid_argument when the datum is outside [-90, 90] x [-180, 180] or not finite.
  EnuConverter(double datum_lat_deg, double datum_lon_deg, double datum_alt_m);
  ~EnuConverter();
  EnuConverter(const EnuConverter&) = delete;
  EnuConverter& operator=(const EnuConverter&) = delete;

  /// Throws std::invalid_argument for a latitude/longitude out of range or not finite.
  Eigen::Vector3d toEnu(double lat_deg, double lon_deg, double alt_m) const;

 private:
  std::unique_ptr<GeographicLib::LocalCartesian> lc_;
};

}  // namespace kinematics
}  // namespace agri_machine_stack
