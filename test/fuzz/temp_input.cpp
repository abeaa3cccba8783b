#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_target.hpp"

namespace agri_fuzz {
namespace {

/// This process's folder of inputs, removed when the program ends.
struct InputDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("agri_fuzz-" + std::to_string(::getpid()));
  InputDir() { std::filesystem::create_directories(path); }
  ~InputDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

const std::filesystem::path& inputDir() {
  static const InputDir dir;
  return dir.path;
}

}  // namespace

TempInput::TempInput(const uint8_t* data, size_t size, const char* suffix) {
  static int n = 0;
  path_ = (inputDir() / ("input" + std::to_string(n++) + suffix)).string();
  std::ofstream(path_, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

TempInput::~TempInput() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace agri_fuzz
