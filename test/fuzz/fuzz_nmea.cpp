// NMEA 0183 sentences and chunks as a receiver or AgIO sends them (guidance::parseNmea never
// throws; what it reads is finite and in range).
#include "agri_machine_stack/guidance/nmea.hpp"
#include "fuzz_target.hpp"

using namespace agri_machine_stack::guidance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const std::string& s : splitSentences(text)) {
    const NmeaParse p = parseNmea(s);
    if (!p.ok) {
      if (p.error.empty()) agri_fuzz::broken("a refused sentence without a reason");
      continue;
    }
    const NmeaData& d = p.data;
    agri_fuzz::finite(d.utc_s, "utc_s");
    agri_fuzz::finite(d.latitude_deg, "latitude");
    agri_fuzz::finite(d.longitude_deg, "longitude");
    agri_fuzz::finite(d.altitude_m, "altitude");
    agri_fuzz::finite(d.speed_mps, "speed");
    agri_fuzz::finite(d.hdop, "hdop");
    agri_fuzz::finite(d.roll_deg, "roll");
    if (d.latitude_deg && std::abs(*d.latitude_deg) > 90.0)
      agri_fuzz::broken("latitude beyond 90 deg");
    if (d.longitude_deg && std::abs(*d.longitude_deg) > 180.0)
      agri_fuzz::broken("longitude beyond 180 deg");
    for (const auto& a : {d.track_rad, d.heading_rad}) {
      if (a && !(*a > -M_PI - 1e-12 && *a <= M_PI + 1e-12))
        agri_fuzz::broken("an angle outside (-pi, pi]");
    }
  }
  return 0;
}
