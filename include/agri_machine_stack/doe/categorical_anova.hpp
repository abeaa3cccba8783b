// ANOVA on categorical factors (orthogonal arrays): main effects from level means and
// chosen two-factor interactions from cell means. ROS-free.
#pragma once

#include <string>
#include <vector>

#include "agri_machine_stack/doe/regression.hpp"

namespace agri_machine_stack {
namespace doe {

struct CategoricalAnova {
  std::vector<AnovaRow> rows;  ///< each factor, each interaction "A*B", residual, total
  const AnovaRow& row(const std::string& source) const;
};

/// levels[f][i]: the level label of run i for factor f. interactions: pairs of factor
/// indices. A residual with no degrees of freedom leaves F and p undefined (NaN).
/// Throws DoeError for a constant response or mismatched lengths.
CategoricalAnova categoricalAnova(const std::vector<std::string>& factor_names,
                                  const std::vector<std::vector<std::string>>& levels,
                                  const std::vector<double>& y,
                                  const std::vector<std::pair<size_t, size_t>>& interactions);

}  // namespace doe
}  // namespace agri_machine_stack
