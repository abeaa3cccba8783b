// JSON form of the spacing indices, shared by `agri spacing` and the field-trial report.
#pragma once

#include <nlohmann/json.hpp>

#include "agri_machine_stack/quality/seed_spacing.hpp"

namespace agri_machine_stack {
namespace quality {

/// count, excluded, multiple_index, miss_index, qualified_index (%), cv_qualified_percent,
/// precision_percent, singulation_percent, mean_m, sd_m and divisions {"I".."V"}.
inline nlohmann::json toJson(const SpacingIndices& r) {
  return {{"count", r.count},
          {"excluded", r.excluded},
          {"multiple_index", r.multiple_index},
          {"miss_index", r.miss_index},
          {"qualified_index", r.qualified_index},
          {"cv_qualified_percent", r.cv_qualified_percent},
          {"precision_percent", r.precision_percent},
          {"singulation_percent", r.singulation},
          {"mean_m", r.mean},
          {"sd_m", r.sd},
          {"divisions", {{"I", r.divisions[0]}, {"II", r.divisions[1]}, {"III", r.divisions[2]},
                         {"IV", r.divisions[3]}, {"V", r.divisions[4]}}}};
}

}  // namespace quality
}  // namespace agri_machine_stack
