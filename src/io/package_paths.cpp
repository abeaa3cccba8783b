#include "agri_machine_stack/io/package_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace agri_machine_stack {
namespace io {
namespace {
namespace fs = std::filesystem;

bool hasData(const fs::path& d) {
  std::error_code ec;
  return fs::is_directory(d / "config", ec) && fs::is_directory(d / "urdf", ec);
}

bool namesUs(const fs::path& package_xml) {
  std::ifstream f(package_xml);
  std::stringstream s;
  s << f.rdbuf();
  return s.str().find("<name>agri_machine_stack</name>") != std::string::npos;
}
}  // namespace

std::string packageShareDir() {
  if (const char* e = std::getenv("AGRI_MACHINE_STACK_SHARE"); e && *e) {
    if (!hasData(e)) {
      throw std::runtime_error(std::string("AGRI_MACHINE_STACK_SHARE=") + e +
                               ": has no config/ and urdf/");
    }
    return e;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share =
        exe.parent_path().parent_path().parent_path() / "share" / "agri_machine_stack";
    if (hasData(share)) return share.string();
    std::ifstream marker(share / "source_dir");
    std::string source;
    if (std::getline(marker, source) && hasData(source)) return source;
  }
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH"); rpp && *rpp) {
    std::stringstream paths(rpp);
    std::string root;
    while (std::getline(paths, root, ':')) {
      if (root.empty() || !fs::is_directory(root, ec)) continue;
      if (namesUs(fs::path(root) / "package.xml") && hasData(root)) return root;
      for (const auto& entry : fs::directory_iterator(root, ec)) {
        if (namesUs(entry.path() / "package.xml") && hasData(entry.path()))
          return entry.path().string();
      }
    }
  }
  throw std::runtime_error(
      "cannot find the agri_machine_stack data (config/, urdf/): not beside " +
      (ec ? std::string("this program") : exe.string()) +
      " (install or devel space), nor in $ROS_PACKAGE_PATH; set AGRI_MACHINE_STACK_SHARE");
}

}  // namespace io
}  // namespace agri_machine_stack
