// Reads a DEM material set (config/dem/materials_*.yaml) into a MaterialTable.
#pragma once

#include <string>

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

/// Throws DemError naming the file and the missing or bad key.
MaterialTable loadMaterials(const std::string& path);

}  // namespace dem
}  // namespace agri_machine_stack
