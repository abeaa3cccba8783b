// AgOpenGPS UDP datagrams: parseFrame checks header, length and CRC; the decoders refuse
// what is not theirs with std::invalid_argument; what they give is finite. A mutated frame
// would nearly always fail its CRC, so an input of odd length gets its last byte made the
// right CRC: the fuzzer then reaches the lengths and the decoders behind the check.
#include <stdexcept>
#include <vector>

#include "agri_machine_stack/guidance/aog_frame.hpp"
#include "fuzz_target.hpp"

using namespace agri_machine_stack::guidance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> datagram(data, data + size);
  if (size % 2 == 1 && size >= 6) datagram.back() = frameCrc(datagram);
  const FrameParse p = parseFrame(datagram);
  if (p.error != FrameError::kNone) {
    if (frameErrorName(p.error).empty()) agri_fuzz::broken("a frame error without a name");
    return 0;
  }
  // Every decoder on every frame: the wrong PGN must be refused, never read.
  try {
    const SteerData s = decodeSteerData(p.frame);
    agri_fuzz::finite(s.speed_mps, "steer speed");
    agri_fuzz::finite(s.steer_angle_rad, "steer angle");
  } catch (const std::invalid_argument&) {
  }
  try {
    const MachineData m = decodeMachineData(p.frame);
    agri_fuzz::finite(m.speed_mps, "machine speed");
  } catch (const std::invalid_argument&) {
  }
  try {
    decodeSections64(p.frame);
  } catch (const std::invalid_argument&) {
  }
  try {
    const CorrectedPosition c = decodeCorrectedPosition(p.frame);
    agri_fuzz::finite(c.latitude_deg, "latitude");
    agri_fuzz::finite(c.longitude_deg, "longitude");
    agri_fuzz::finite(c.yaw_rad, "yaw");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
