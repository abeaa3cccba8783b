// A soil-bin scenario file (config/dem/*.yaml): loadSoilBinConfig refuses every bad file with
// dem::DemError naming it, before any particle exists. The input's text follows a
// `materials:` line of the project's VRT materials, so the fuzzer reaches the scenario keys.
#include <fstream>

#include "agri_machine_stack/dem/soil_bin_run.hpp"
#include "fuzz_target.hpp"

using namespace agri_machine_stack::dem;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string head =
      std::string("materials: ") + AMS_SOURCE_DIR + "/config/dem/materials_vrt.yaml\n";
  std::string text = head + std::string(reinterpret_cast<const char*>(data), size);
  const agri_fuzz::TempInput in(reinterpret_cast<const uint8_t*>(text.data()), text.size(),
                                ".yaml");
  try {
    const SoilBinConfig c = loadSoilBinConfig(in.path());
    agri_fuzz::finite(c.depth, "depth");
    agri_fuzz::finite(c.distance, "distance");
    if (!(c.box_length > 0.0)) agri_fuzz::broken("a box length that is not positive passed");
    if (!(c.heightmap_cell > 0.0))
      agri_fuzz::broken("a heightmap cell that is not positive passed");
  } catch (const DemError& e) {
    if (std::string(e.what()).find(in.path()) == std::string::npos)
      agri_fuzz::broken(std::string("an error that does not name the file: ") + e.what());
  }
  return 0;
}
