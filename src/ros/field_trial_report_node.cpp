#include "agri_machine_stack/ros/field_trial_report_node.hpp"

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>

#include "agri_machine_stack/SeedSpacing.h"
#include "agri_machine_stack/quality/indices_json.hpp"
#include "agri_machine_stack/ros/param_reader.hpp"

namespace agri_machine_stack {
namespace ros_io {
namespace {
std::string f2(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v;
  return s.str();
}
}  // namespace

FieldTrialReportNode::FieldTrialReportNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
  ParamReader p(pnh);
  output_dir_ = p.text("output_dir", "field_trial_report");
  bag_ = p.text("bag", "(live)");
  subs_.push_back(nh_.subscribe<SeedSpacing>("seeding/spacings", 5000, [this](const SeedSpacing::ConstPtr& m) {
    auto& r = rows_[static_cast<int>(m->row)];
    r.nominal = m->nominal_spacing;
    r.spacings.push_back(m->spacing);
  }));
  subs_.push_back(nh_.subscribe<SeedingUniformity>("seeding/uniformity", 100, [this](const SeedingUniformity::ConstPtr& m) {
    last_uniformity_ = *m;
    along_.emplace_back(m->header.stamp.toSec(), *m);
  }));
  subs_.push_back(nh_.subscribe<SeedbedQuality>("seedbed/quality", 100, [this](const SeedbedQuality::ConstPtr& m) {
    last_seedbed_ = *m;
  }));
  subs_.push_back(nh_.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    for (const auto& s : m->status) {
      if (s.level != diagnostic_msgs::DiagnosticStatus::OK && s.name.find("seeding") != std::string::npos) {
        monitor_warnings_[s.name] = s.message;
        ++monitor_warning_counts_[s.name];
      }
    }
  }));
}

FieldTrialReportNode::~FieldTrialReportNode() {
  try {
    write();
  } catch (const std::exception& e) {
    std::cerr << "field_trial_report: " << e.what() << "\n";
  }
}

void FieldTrialReportNode::write() {
  if (written_) return;
  written_ = true;
  std::system(("mkdir -p '" + output_dir_ + "'").c_str());
  if (last_uniformity_) {
    for (const auto& r : last_uniformity_->rows) {
      auto& d = rows_[static_cast<int>(r.row)];
      d.crop = r.crop;
      d.nominal = r.nominal_spacing;
    }
  }
  nlohmann::json j;
  j["bag"] = bag_;
  j["standard"] = "GB/T 6973-2005 seed spacing; GB/T 5668-2017 seedbed";
  j["rows"] = nlohmann::json::object();
  std::vector<double> pooled;
  nlohmann::json data;
  data["rows"] = nlohmann::json::object();
  for (const auto& kv : rows_) {
    const auto& d = kv.second;
    const double xr = d.nominal > 0 ? d.nominal : 1.0;
    const auto r = quality::spacingIndices(d.spacings, xr);
    nlohmann::json row = quality::toJson(r);
    row["crop"] = d.crop;
    row["nominal_spacing_m"] = d.nominal;
    j["rows"][std::to_string(kv.first)] = row;
    for (double x : d.spacings) pooled.push_back(x / xr);
    std::vector<double> units;
    for (double x : d.spacings) units.push_back(x / xr);
    data["rows"][std::to_string(kv.first)] = {{"crop", d.crop}, {"spacings_xr", units},
                                             {"singulation_percent", r.singulation}};
  }
  j["planter"] = quality::toJson(quality::spacingIndices(pooled, 1.0));
  if (last_seedbed_) {
    const auto& q = *last_seedbed_;
    j["seedbed"] = {{"flatness_mm", q.flatness_mm}, {"profile_lines", q.profile_lines},
                    {"straw_cleaning_rate_percent", q.straw_cleaning_rate_percent},
                    {"straw_bins", q.straw_bins}, {"tillage_depth_mean_m", q.tillage_depth_mean},
                    {"tillage_depth_sd_m", q.tillage_depth_sd},
                    {"depth_stability_percent", q.depth_stability_percent},
                    {"depth_readings", q.depth_readings}};
  }
  if (rows_.empty()) warnings_.insert("no seed spacings were measured (no seed drops on " + nh_.resolveName("seed_drops") + " or no ground speed)");
  for (const auto& kv : monitor_warnings_) {
    warnings_.insert(kv.first + " (" + std::to_string(monitor_warning_counts_[kv.first]) +
                     " non-OK reports), last: " + kv.second);
  }
  j["warnings"] = std::vector<std::string>(warnings_.begin(), warnings_.end());
  data["along"] = nlohmann::json::array();
  for (const auto& a : along_) {
    data["along"].push_back({{"t", a.first}, {"qualified", a.second.window.qualified_index},
                             {"multiple", a.second.window.multiple_index},
                             {"miss", a.second.window.miss_index}, {"count", a.second.window.count}});
  }
  std::ofstream(output_dir_ + "/report.json") << j.dump(2) << "\n";
  std::ofstream(output_dir_ + "/plot_data.json") << data.dump() << "\n";
  std::ofstream md(output_dir_ + "/report.md");
  md << "# Field-trial test report\n\nBag: " << bag_ << "\n\n## Seed spacing (GB/T 6973-2005)\n\n"
     << "| row | crop | Xr (mm) | spacings | qualified % | multiple % | miss % | CV % | precision % | I | II | III | IV | V |\n"
     << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  auto line = [&](const std::string& name, const std::string& crop, const std::string& xr, const nlohmann::json& f) {
    md << "| " << name << " | " << crop << " | " << xr << " | " << f["count"] << " | "
       << f2(f["qualified_index"]) << " | " << f2(f["multiple_index"]) << " | " << f2(f["miss_index"])
       << " | " << f2(f["cv_qualified_percent"]) << " | " << f2(f["precision_percent"]);
    for (const char* k : {"I", "II", "III", "IV", "V"}) md << " | " << f["divisions"][k];
    md << " |\n";
  };
  for (const auto& kv : rows_) {
    line(std::to_string(kv.first), kv.second.crop, f2(1000 * kv.second.nominal), j["rows"][std::to_string(kv.first)]);
  }
  line("planter", "all", "(per row)", j["planter"]);
  if (j.contains("seedbed")) {
    const auto& s = j["seedbed"];
    md << "\n## Seedbed (GB/T 5668-2017)\n\n| figure | value |\n| --- | ---: |\n"
       << "| flatness S (mm), " << s["profile_lines"] << " lines | " << f2(s["flatness_mm"]) << " |\n"
       << "| tillage depth mean (mm), " << s["depth_readings"] << " readings | "
       << f2(1000 * s["tillage_depth_mean_m"].get<double>()) << " |\n"
       << "| depth stability U (%) | " << f2(s["depth_stability_percent"]) << " |\n";
  }
  if (!warnings_.empty()) {
    md << "\n## Warnings\n\n";
    for (const auto& w : warnings_) md << "- " << w << "\n";
  }
  md << "\n![spacing histogram](spacing_histogram.png)\n\n![indices along the pass](indices_along_pass.png)\n\n"
     << "![singulation per row](singulation_per_row.png)\n";
  md.close();
  const std::string cmd = "/usr/bin/python3 '" + std::string(AMS_SOURCE_DIR) +
                          "/scripts/trial_plots.py' '" + output_dir_ + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "field_trial_report: plotting failed: " << cmd << "\n";
  std::cerr << "field_trial_report: wrote " << output_dir_ << "/report.md\n";
}

}  // namespace ros_io
}  // namespace agri_machine_stack
