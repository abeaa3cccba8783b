// Markdown and JSON renderings of DOE fits and ANOVA tables for `agri doe`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agri_machine_stack/doe/categorical_anova.hpp"
#include "agri_machine_stack/doe/desirability.hpp"
#include "agri_machine_stack/doe/regression.hpp"

namespace agri_machine_stack {
namespace cli {

nlohmann::json anovaJson(const std::vector<doe::AnovaRow>& rows);
nlohmann::json fitJson(const doe::FitResult& fit);
std::string anovaMarkdown(const std::vector<doe::AnovaRow>& rows);
std::string fitMarkdown(const doe::FitResult& fit, const std::string& model_label);
/// Number or null (NaN, Inf).
nlohmann::json numberOrNull(double v);

}  // namespace cli
}  // namespace agri_machine_stack
