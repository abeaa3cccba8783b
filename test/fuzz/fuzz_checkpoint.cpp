// A DEM checkpoint edited byte by byte: loadCheckpoint refuses every broken file with
// dem::DemError and never reads out of bounds. Random bytes would only ever fail the checksum,
// so the input is a list of edits to a real checkpoint (a pile of 12 spheres with contact
// history and a bond), and the checksum is made right again after them unless the input asks
// not to: the fuzzer then reaches the counts, lengths, species and ids inside.
//   byte 0: bit 0 keeps the checksum as it is, bit 1 cuts the file at the length in bytes 1-2
//   then:   (offset low, offset high, value) triples written into the file
#include <cstring>
#include <fstream>
#include <vector>

#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/dem/materials_yaml.hpp"
#include "fuzz_target.hpp"

using namespace agri_machine_stack::dem;

namespace {

std::unique_ptr<Simulation> pile() {
  auto sim = std::make_unique<Simulation>(
      loadMaterials(std::string(AMS_SOURCE_DIR) + "/config/dem/materials_vrt.yaml"),
      SimulationOptions{});
  const int soil = sim->materials().index("tilled");
  for (int i = 0; i < 12; ++i)
    sim->particles().add(Vec3(0.0098 * (i % 3), 0.0098 * ((i / 3) % 2), 0.005 + 0.0098 * (i / 6)),
                         0.005, 1800.0, soil);
  sim->addWall({Vec3::Zero(), Vec3::UnitZ(), sim->materials().index("pan"), Vec3::Zero()});
  return sim;
}

const std::vector<char>& valid() {
  static const std::vector<char> bytes = [] {
    auto sim = pile();
    sim->initialise();
    sim->bondTouching();
    sim->run(200);
    const agri_fuzz::TempInput out(nullptr, 0, ".ckpt");
    saveCheckpoint(*sim, out.path());
    std::ifstream f(out.path(), std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(f), {});
  }();
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<char> file = valid();
  const uint8_t flags = size > 0 ? data[0] : 0;
  size_t k = 1;
  if ((flags & 2) && size >= 3) {
    file.resize(std::min(file.size(), static_cast<size_t>(data[1] | (data[2] << 8))));
    k = 3;
  }
  for (; k + 3 <= size; k += 3) {
    const size_t at = static_cast<size_t>(data[k] | (data[k + 1] << 8));
    if (at < file.size()) file[at] = static_cast<char>(data[k + 2]);
  }
  // magic (8), version (4), payload length (8), payload, FNV-1a 64 of the payload (8).
  if (!(flags & 1) && file.size() >= 28) {
    uint64_t len = 0;
    std::memcpy(&len, file.data() + 12, 8);
    if (len <= file.size() - 28) {
      const uint64_t sum = fnv1a64(file.data() + 20, len);
      std::memcpy(file.data() + 20 + len, &sum, 8);
    }
  }
  const agri_fuzz::TempInput in(reinterpret_cast<const uint8_t*>(file.data()), file.size(),
                                ".ckpt");
  auto sim = pile();
  try {
    loadCheckpoint(*sim, in.path());
  } catch (const DemError& e) {
    if (std::string(e.what()).find(in.path()) == std::string::npos)
      agri_fuzz::broken(std::string("an error that does not name the file: ") + e.what());
  }
  return 0;
}
