// The design points `agri doe sweep` writes and its workers read back (point.yaml):
// readPointFile refuses what is not a point with doe::DoeError; every value is finite.
#include "agri_machine_stack/doe/model_terms.hpp"
#include "agri_machine_stack/doe/sweep_files.hpp"
#include "fuzz_target.hpp"

using namespace agri_machine_stack::doe;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const agri_fuzz::TempInput in(data, size, ".yaml");
  long index = -1;
  try {
    for (const auto& kv : readPointFile(in.path(), index))
      agri_fuzz::finite(kv.second, "a point value");
  } catch (const DoeError&) {
  }
  return 0;
}
