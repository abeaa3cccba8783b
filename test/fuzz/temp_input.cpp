#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_target.hpp"

namespace agri_fuzz {

TempInput::TempInput(const uint8_t* data, size_t size, const char* suffix) {
  static int n = 0;
  const auto dir =
      std::filesystem::temp_directory_path() / ("agri_fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  path_ = (dir / ("input" + std::to_string(n++) + suffix)).string();
  std::ofstream(path_, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

TempInput::~TempInput() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace agri_fuzz
