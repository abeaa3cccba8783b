#include "agri_machine_stack/quality/trial_report.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "agri_machine_stack/io/package_paths.hpp"
#include "agri_machine_stack/io/run_program.hpp"
#include "agri_machine_stack/quality/indices_json.hpp"

namespace agri_machine_stack {
namespace quality {
namespace {

/// A figure with 2 decimals, "—" when it is null (not available).
std::string f2(const nlohmann::json& v) {
  if (v.is_null()) return "—";
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v.get<double>();
  return s.str();
}

nlohmann::json defined(bool ok, double v) { return ok ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

nlohmann::json TrialReport::reportJson() const {
  nlohmann::json j;
  j["bag"] = bag;
  j["standard"] = "GB/T 6973-2005 seed spacing; GB/T 5668-2017 seedbed";
  j["rows"] = nlohmann::json::object();
  std::vector<double> pooled;
  for (const auto& kv : rows) {
    const auto& d = kv.second;
    const double xr = d.nominal > 0 ? d.nominal : 1.0;
    nlohmann::json row = toJson(spacingIndices(d.spacings, xr));
    row["crop"] = d.crop;
    row["nominal_spacing_m"] = d.nominal;
    j["rows"][std::to_string(kv.first)] = row;
    for (double x : d.spacings) pooled.push_back(x / xr);
  }
  j["planter"] = toJson(spacingIndices(pooled, 1.0));
  if (seedbed) {
    const auto& q = *seedbed;
    const bool lines = q.profile_lines > 0, depths = q.depth_readings >= 2;
    j["seedbed"] = {
        {"flatness_mm", defined(lines, q.flatness_mm)},
        {"profile_lines", q.profile_lines},
        {"straw_cleaning_rate_percent", defined(q.straw_bins > 0, q.straw_cleaning_rate_percent)},
        {"straw_bins", q.straw_bins},
        {"tillage_depth_mean_m", defined(depths, q.tillage_depth_mean)},
        {"tillage_depth_sd_m", defined(depths, q.tillage_depth_sd)},
        {"depth_stability_percent",
         defined(depths && q.tillage_depth_mean > 0, q.depth_stability_percent)},
        {"depth_readings", q.depth_readings}};
  }
  if (!messages.empty()) {
    j["messages"] = nlohmann::json::object();
    for (const auto& kv : messages) {
      nlohmann::json m = {{"in_bag", kv.second.in_bag}, {"received", kv.second.received}};
      if (kv.second.received != kv.second.in_bag)
        m["lost"] = static_cast<long>(kv.second.in_bag) - static_cast<long>(kv.second.received);
      j["messages"][kv.first] = m;
    }
  }
  j["warnings"] = std::vector<std::string>(warnings.begin(), warnings.end());
  return j;
}

nlohmann::json TrialReport::plotData() const {
  nlohmann::json data;
  data["rows"] = nlohmann::json::object();
  for (const auto& kv : rows) {
    const auto& d = kv.second;
    const double xr = d.nominal > 0 ? d.nominal : 1.0;
    // The histogram's bins (kHistogramBins of kHistogramBin Xr from 0): counted here, so that
    // an hour-long trial's hundreds of thousands of spacings are not handed to the plotting.
    std::vector<size_t> counts(kHistogramBins, 0);
    size_t above = 0;
    for (double x : d.spacings) {
      const double u = x / xr / kHistogramBin;
      if (u >= 0 && u < static_cast<double>(kHistogramBins)) {
        ++counts[static_cast<size_t>(u)];
      } else {
        ++above;
      }
    }
    const auto r = spacingIndices(d.spacings, xr);
    data["rows"][std::to_string(kv.first)] = {
        {"crop", d.crop},
        {"count", d.spacings.size()},
        {"histogram_xr", {{"bin", kHistogramBin}, {"counts", counts}, {"outside", above}}},
        {"singulation_percent", defined(r.available, r.singulation)}};
  }
  data["along"] = nlohmann::json::array();
  for (const auto& a : along) {
    data["along"].push_back({{"t", a.t},
                             {"qualified", a.qualified},
                             {"multiple", a.multiple},
                             {"miss", a.miss},
                             {"count", a.count}});
  }
  return data;
}

std::string TrialReport::markdown() const {
  const nlohmann::json j = reportJson();
  std::ostringstream md;
  md << "# Field-trial test report\n\nBag: " << bag << "\n\n";
  // What is missing or was lost comes first.
  size_t spacings = 0;
  for (const auto& kv : rows) spacings += kv.second.spacings.size();
  if (spacings == 0)
    md << "**No seed spacings were measured: every seeding index is undefined (—).**\n\n";
  if (!seedbed || seedbed->profile_lines == 0)
    md << "**No surface profile lines were measured: the flatness is undefined (—).**\n\n";
  size_t lost = 0;
  for (const auto& kv : messages)
    lost += kv.second.in_bag > kv.second.received ? kv.second.in_bag - kv.second.received : 0;
  if (lost > 0) {
    md << "**Warning: " << lost
       << " messages of the bag were not received (see Messages below): the figures "
       << "leave them out. `agri bag report` reads every message.**\n\n";
  }
  md << "## Seed spacing (GB/T 6973-2005)\n\n"
     << "| row | crop | Xr (mm) | spacings | qualified % | multiple % | miss % | CV % | precision "
        "% | I | II | III | IV | V |\n"
     << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
        "| ---: |\n";
  auto line = [&](const std::string& name, const std::string& crop, const std::string& xr,
                  const nlohmann::json& f) {
    md << "| " << name << " | " << crop << " | " << xr << " | " << f["count"] << " | "
       << f2(f["qualified_index"]) << " | " << f2(f["multiple_index"]) << " | "
       << f2(f["miss_index"]) << " | " << f2(f["cv_qualified_percent"]) << " | "
       << f2(f["precision_percent"]);
    for (const char* k : {"I", "II", "III", "IV", "V"}) md << " | " << f["divisions"][k];
    md << " |\n";
  };
  for (const auto& kv : rows) {
    line(std::to_string(kv.first), kv.second.crop, f2(1000 * kv.second.nominal),
         j["rows"][std::to_string(kv.first)]);
  }
  line("planter", "all", "(per row)", j["planter"]);
  if (j.contains("seedbed")) {
    const auto& s = j["seedbed"];
    const nlohmann::json depth_mm =
        s["tillage_depth_mean_m"].is_null()
            ? nlohmann::json()
            : nlohmann::json(1000 * s["tillage_depth_mean_m"].get<double>());
    md << "\n## Seedbed (GB/T 5668-2017)\n\n| figure | value |\n| --- | ---: |\n"
       << "| flatness S (mm), " << s["profile_lines"] << " lines | " << f2(s["flatness_mm"])
       << " |\n"
       << "| tillage depth mean (mm), " << s["depth_readings"] << " readings | " << f2(depth_mm)
       << " |\n"
       << "| depth stability U (%) | " << f2(s["depth_stability_percent"]) << " |\n";
  }
  if (!messages.empty()) {
    md << "\n## Messages\n\n| topic | in the bag | received | lost |\n| --- | ---: | ---: | ---: "
          "|\n";
    for (const auto& kv : messages) {
      md << "| " << kv.first << " | " << kv.second.in_bag << " | " << kv.second.received << " | "
         << (kv.second.in_bag > kv.second.received ? kv.second.in_bag - kv.second.received : 0)
         << " |\n";
    }
  }
  if (!warnings.empty()) {
    md << "\n## Warnings\n\n";
    for (const auto& w : warnings) md << "- " << w << "\n";
  }
  md << "\n![spacing histogram](spacing_histogram.png)\n\n![indices along the "
        "pass](indices_along_pass.png)\n\n"
     << "![singulation per row](singulation_per_row.png)\n";
  return md.str();
}

bool TrialReport::write(const std::string& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw QualityError(dir + ": cannot create the report folder (" + ec.message() + ")");
  std::ofstream(dir + "/report.json") << reportJson().dump(2) << "\n";
  std::ofstream(dir + "/plot_data.json") << plotData().dump() << "\n";
  {
    std::ofstream csv(dir + "/spacings.csv");
    csv << "row,spacing_m,spacing_xr\n";
    csv.precision(9);
    for (const auto& kv : rows) {
      const double xr = kv.second.nominal > 0 ? kv.second.nominal : 1.0;
      for (double x : kv.second.spacings) csv << kv.first << ',' << x << ',' << x / xr << '\n';
    }
    if (!csv) throw QualityError(dir + "/spacings.csv: cannot be written");
  }
  std::ofstream md(dir + "/report.md");
  md << markdown();
  md.close();
  if (!md) throw QualityError(dir + "/report.md: cannot be written");
  const std::string script = io::packageShareDir() + "/scripts/trial_plots.py";
  if (io::runProgram({"/usr/bin/python3", script, dir}) != 0) {
    std::cerr << "field trial report: plotting failed: " << script << " " << dir << "\n";
    return false;
  }
  return true;
}

}  // namespace quality
}  // namespace agri_machine_stack
