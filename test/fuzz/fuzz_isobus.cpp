// candump -l lines as `agri isobus decode` and the replay read them: parseCandumpLine and the
// decoders refuse a bad line or frame with std::invalid_argument; what they give is finite.
#include <sstream>
#include <stdexcept>

#include "agri_machine_stack/guidance/isobus.hpp"
#include "fuzz_target.hpp"

using namespace agri_machine_stack::guidance::isobus;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  while (std::getline(in, line)) {
    CandumpLine c;
    try {
      c = parseCandumpLine(line);
    } catch (const std::invalid_argument&) {
      continue;
    }
    agri_fuzz::finite(c.time_s, "candump time");
    const CanFrame& f = c.frame;
    if (f.data.size() > 8) agri_fuzz::broken("a CAN frame of more than 8 bytes");
    try {
      const SpeedDistance s = decodeSpeedDistance(f);
      agri_fuzz::finite(s.speed_mps, "speed");
      agri_fuzz::finite(s.distance_m, "distance");
    } catch (const std::invalid_argument&) {
    }
    try {
      const RearHitch h = decodeRearHitch(f);
      agri_fuzz::finite(h.position_percent, "hitch position");
      agri_fuzz::finite(h.draft_n, "draft");
    } catch (const std::invalid_argument&) {
    }
    try {
      const RearPto p = decodeRearPto(f);
      agri_fuzz::finite(p.speed_rpm, "PTO speed");
    } catch (const std::invalid_argument&) {
    }
    try {
      const SpeedCommand s = decodeMachineSelectedSpeedCommand(f);
      agri_fuzz::finite(s.speed_mps, "speed command");
    } catch (const std::invalid_argument&) {
    }
    try {
      decodeProcessData(f.data);
    } catch (const std::invalid_argument&) {
    }
    decodeId(f.id);
  }
  return 0;
}
