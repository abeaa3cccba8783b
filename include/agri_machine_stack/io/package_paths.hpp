// Where the package's data lives at run time (config/, urdf/, scripts/), found without a
// path compiled into the binaries.
#pragma once

#include <string>

namespace agri_machine_stack {
namespace io {

/// The folder holding config/, urdf/ and scripts/, the first of:
/// 1. $AGRI_MACHINE_STACK_SHARE;
/// 2. the install space: <prefix>/share/agri_machine_stack beside <prefix>/lib/agri_machine_stack,
///    where the running program lives;
/// 3. the devel space: the source folder named in <devel>/share/agri_machine_stack/source_dir
///    (written by CMake);
/// 4. the folder in $ROS_PACKAGE_PATH whose package.xml names agri_machine_stack.
/// Throws std::runtime_error saying what was tried.
std::string packageShareDir();

}  // namespace io
}  // namespace agri_machine_stack
