#include "agri_machine_stack/doe/categorical_anova.hpp"

#include <cmath>
#include <limits>
#include <map>

namespace agri_machine_stack {
namespace doe {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Sum over groups of n_g (mean_g - grand)^2, and the number of groups.
double groupSS(const std::vector<std::string>& keys, const std::vector<double>& y, double grand,
               int& groups) {
  std::map<std::string, std::pair<double, int>> acc;
  for (size_t i = 0; i < y.size(); ++i) {
    acc[keys[i]].first += y[i];
    acc[keys[i]].second += 1;
  }
  double ss = 0.0;
  for (const auto& kv : acc) {
    const double m = kv.second.first / kv.second.second;
    ss += kv.second.second * (m - grand) * (m - grand);
  }
  groups = static_cast<int>(acc.size());
  return ss;
}
}  // namespace

const AnovaRow& CategoricalAnova::row(const std::string& source) const {
  for (const auto& r : rows) {
    if (r.source == source) return r;
  }
  throw DoeError("no ANOVA row \"" + source + "\"");
}

CategoricalAnova categoricalAnova(const std::vector<std::string>& names,
                                  const std::vector<std::vector<std::string>>& levels,
                                  const std::vector<double>& y,
                                  const std::vector<std::pair<size_t, size_t>>& interactions) {
  const size_t n = y.size();
  if (levels.size() != names.size()) throw DoeError("one level column per factor is needed");
  for (const auto& l : levels) {
    if (l.size() != n) throw DoeError("level columns and the response differ in length");
  }
  double grand = 0.0;
  for (double v : y) grand += v;
  grand /= static_cast<double>(n);
  double sst = 0.0;
  for (double v : y) sst += (v - grand) * (v - grand);
  if (!(sst > 0.0)) throw DoeError("the response is constant");
  CategoricalAnova out;
  double ss_sum = 0.0;
  int df_sum = 0;
  std::vector<double> main_ss(names.size());
  std::vector<int> main_df(names.size());
  for (size_t f = 0; f < names.size(); ++f) {
    int g = 0;
    main_ss[f] = groupSS(levels[f], y, grand, g);
    main_df[f] = g - 1;
    out.rows.push_back(AnovaRow{names[f], main_ss[f], main_df[f], 0, 0, 0});
    ss_sum += main_ss[f];
    df_sum += main_df[f];
  }
  for (const auto& ia : interactions) {
    if (ia.first >= names.size() || ia.second >= names.size() || ia.first == ia.second) {
      throw DoeError("an interaction names an unknown factor or the same one twice");
    }
    std::vector<std::string> cell(n);
    for (size_t i = 0; i < n; ++i) cell[i] = levels[ia.first][i] + "|" + levels[ia.second][i];
    int g = 0;
    const double ss = groupSS(cell, y, grand, g) - main_ss[ia.first] - main_ss[ia.second];
    const int df = main_df[ia.first] * main_df[ia.second];
    out.rows.push_back(AnovaRow{names[ia.first] + "*" + names[ia.second], ss, df, 0, 0, 0});
    ss_sum += ss;
    df_sum += df;
  }
  const int df_res = static_cast<int>(n) - 1 - df_sum;
  const double ss_res = sst - ss_sum;
  const double ms_res = df_res > 0 ? ss_res / df_res : kNaN;
  for (auto& r : out.rows) {
    r.ms = r.df > 0 ? r.ss / r.df : kNaN;
    r.f = df_res > 0 ? r.ms / ms_res : kNaN;
    r.p = df_res > 0 ? fTailP(r.f, r.df, df_res) : kNaN;
  }
  out.rows.push_back(AnovaRow{"residual", ss_res, df_res, ms_res, kNaN, kNaN});
  out.rows.push_back(AnovaRow{"total", sst, static_cast<int>(n) - 1, kNaN, kNaN, kNaN});
  return out;
}

}  // namespace doe
}  // namespace agri_machine_stack
