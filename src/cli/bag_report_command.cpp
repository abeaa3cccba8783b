// `agri bag report BAG [--implement plant] [--out DIR] [--json]`: the field-trial report
// straight from the bag. Every message is read through the rosbag C++ API in time order and
// fed to the same ROS-free monitors that seeding_monitor_node and seedbed_quality_node wrap,
// with the same settings files; no clock, no master, nothing dropped.
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/Range.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "agri_machine_stack/SeedDrop.h"
#include "agri_machine_stack/StrawCounts.h"
#include "agri_machine_stack/cli/commands.hpp"
#include "agri_machine_stack/io/package_paths.hpp"
#include "agri_machine_stack/machine/machine_description.hpp"
#include "agri_machine_stack/quality/seedbed_monitor.hpp"
#include "agri_machine_stack/quality/seeding_monitor.hpp"
#include "agri_machine_stack/ros/quality_ros_converter.hpp"
#include "agri_machine_stack/ros/trial_bag.hpp"

namespace agri_machine_stack {
namespace cli {
namespace {

struct ReportOptions {
  std::string bag, implement = "plant", out;
  bool json = false;
};

YAML::Node loadYaml(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

double number(const YAML::Node& n, const std::string& key, double fallback,
              const std::string& file) {
  if (!n[key]) return fallback;
  try {
    return n[key].as<double>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(file + ": " + key + " must be a number");
  }
}

/// The seeding monitor's settings as the node reads them: rows from the implement URDF,
/// Xr from config/planter_settings.yaml, the rest from config/seeding_monitor_node.yaml.
quality::MonitorConfig monitorConfig(const machine::ImplementDescription& impl,
                                     const std::string& urdf, const YAML::Node& n,
                                     const std::string& node) {
  const std::string settings = io::packageShareDir() + "/config/planter_settings.yaml";
  const YAML::Node s = loadYaml(settings);
  quality::MonitorConfig c;
  for (const auto& r : impl.row_units) {
    if (!s["nominal_spacing"] || !s["nominal_spacing"][r.crop]) {
      throw std::runtime_error(settings + ": nominal_spacing needs the crop \"" + r.crop +
                               "\" of " + urdf + " row " + std::to_string(r.row));
    }
    c.rows.push_back({r.row, r.crop, s["nominal_spacing"][r.crop].as<double>()});
  }
  c.debounce = number(n, "debounce", c.debounce, node);
  c.reorder_window = number(n, "reorder_window", c.reorder_window, node);
  c.window_spacings = static_cast<size_t>(
      number(n, "window_spacings", static_cast<double>(c.window_spacings), node));
  c.stop_speed = number(n, "stop_speed", c.stop_speed, node);
  c.blocked_distance = number(n, "blocked_distance", c.blocked_distance, node);
  c.input_timeout = number(n, "input_timeout", c.input_timeout, node);
  return c;
}

void bagReport(const ReportOptions& o) {
  const std::string urdf = io::packageShareDir() + "/urdf/" + o.implement + ".urdf";
  if (!std::filesystem::exists(urdf)) {
    throw std::runtime_error("--implement " + o.implement + ": there is no " + urdf);
  }
  std::ifstream uf(urdf);
  std::stringstream xml;
  xml << uf.rdbuf();
  const auto impl = machine::parseImplement(xml.str(), urdf);
  const std::string sq_file = io::packageShareDir() + "/config/seedbed_quality_node.yaml";
  const std::string sm_file = io::packageShareDir() + "/config/seeding_monitor_node.yaml";
  const YAML::Node sq = loadYaml(sq_file), sm = loadYaml(sm_file);
  quality::SeedbedMonitor seedbed(static_cast<size_t>(number(sq, "profile_lines", 10, sq_file)),
                                  static_cast<size_t>(number(sq, "depth_readings", 50, sq_file)));
  std::unique_ptr<quality::SeedingMonitor> seeding;
  std::map<int, quality::MonitorRowConfig> row_config;
  if (!impl.row_units.empty()) {
    const quality::MonitorConfig cfg = monitorConfig(impl, urdf, sm, sm_file);
    for (const auto& r : cfg.rows) row_config[r.row] = r;
    seeding = std::make_unique<quality::SeedingMonitor>(cfg);
  }
  const double publish_every = 1.0 / number(sm, "rate", 2.0, sm_file);

  rosbag::Bag bag;
  try {
    bag.open(o.bag, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(o.bag + ": not a readable bag (" + e.what() + ")");
  }
  quality::TrialReport report;
  report.bag = o.bag;
  std::vector<std::string> topics;
  {
    rosbag::View all(bag);
    std::string found;
    for (const auto* c : all.getConnections()) {
      found += (found.empty() ? "" : ", ") + c->topic + " (" + c->datatype + ")";
      const auto it = ros_wrappers::trialBagTopics().find(c->topic);
      if (it == ros_wrappers::trialBagTopics().end()) continue;
      if (c->datatype != it->second) {
        throw std::runtime_error(o.bag + ": " + c->topic + " carries " + c->datatype +
                                 ", expected " + it->second);
      }
      topics.push_back(c->topic);
    }
    if (topics.empty() && all.size() > 0) {
      throw std::runtime_error(o.bag +
                               ": none of the field-trial topics (docs/quality_and_planter.md, "
                               "\"Field-trial bag layout\"); it has " +
                               found);
    }
  }
  for (const auto& t : topics) report.messages[t] = {};
  std::map<int, quality::TrialRow>& rows = report.rows;
  std::vector<std::string> rejected;
  auto take = [&](const std::vector<quality::MeasuredSpacing>& spacings) {
    for (const auto& s : spacings) {
      auto& row = rows[s.row];
      row.nominal = row_config[s.row].nominal_spacing;
      row.crop = row_config[s.row].crop;
      row.spacings.push_back(s.spacing);
    }
  };
  double now = 0.0, next_publish = -1.0;
  size_t drops = 0;
  try {
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    for (const rosbag::MessageInstance& m : view) {
      now = m.getTime().toSec();
      auto& count = report.messages[m.getTopic()];
      ++count.in_bag;
      ++count.received;
      std::string why;
      if (auto d = m.instantiate<SeedDrop>()) {
        ++drops;
        if (seeding && !seeding->addDrop(static_cast<int>(d->row), d->sensor_time.toSec(), why))
          report.warnings.insert(why);
      } else if (auto od = m.instantiate<nav_msgs::Odometry>()) {
        if (seeding && !seeding->addSpeed(od->header.stamp.toSec(), od->twist.twist.linear.x, why))
          report.warnings.insert(why);
      } else if (auto g = m.instantiate<geometry_msgs::TwistStamped>()) {
        if (seeding && !seeding->addSpeed(g->header.stamp.toSec(), g->twist.linear.x, why))
          report.warnings.insert(why);
      } else if (auto pc = m.instantiate<sensor_msgs::PointCloud2>()) {
        try {
          seedbed.addLine(ros_wrappers::profileFromCloud(*pc, m.getTopic()));
        } catch (const std::invalid_argument& e) {
          report.warnings.insert(e.what());
        }
      } else if (auto rg = m.instantiate<sensor_msgs::Range>()) {
        if (!seedbed.addDepth(rg->range))
          report.warnings.insert("dropped a non-finite depth on " + m.getTopic());
      } else if (auto st = m.instantiate<StrawCounts>()) {
        seedbed.setStraw(st->before, st->after);
      }
      // As the monitor node's timer does: spacings of the drops older than the reorder
      // window, and the window indices for the pass plot.
      if (seeding && now >= next_publish) {
        next_publish = now + publish_every;
        take(seeding->process(now, false, rejected));
        const auto w = seeding->windowAll();
        report.along.push_back({now, w.qualified_index, w.multiple_index, w.miss_index,
                                static_cast<unsigned>(w.count)});
      }
    }
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(o.bag + ": cannot be read to the end (" + e.what() +
                             "): truncated or damaged");
  }
  if (seeding) take(seeding->process(now, true, rejected));
  for (const auto& r : rejected) report.warnings.insert(r + " on /seed_drops");
  std::string problem;
  report.seedbed = seedbed.figures(&problem);
  if (!problem.empty()) report.warnings.insert(problem);
  if (report.rows.empty()) {
    report.warnings.insert(
        drops == 0 ? "no seed spacings were measured (no seed drops on /seed_drops)"
                   : "no seed spacings were measured (no ground speed, or one drop per row)");
  }
  if (!seeding)
    report.warnings.insert(urdf + " has no row units: the seeding indices are not measured");
  const std::string out =
      o.out.empty() ? std::filesystem::path(o.bag).stem().string() + "_report" : o.out;
  report.write(out);
  if (o.json) std::cout << report.reportJson().dump(2) << "\n";
  size_t read = 0;
  for (const auto& kv : report.messages) read += kv.second.in_bag;
  std::cerr << "agri bag report: " << read << " messages read, report in " << out << "/report.md\n";
}

}  // namespace

void addBagReportCommand(CLI::App& bag) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* r = bag.add_subcommand(
      "report", "the field-trial report straight from a bag (every message, no clock)");
  r->add_option("bag", o->bag,
                "field-trial bag (docs/quality_and_planter.md: Field-trial bag layout)")
      ->required();
  r->add_option("--implement", o->implement,
                "implement URDF in urdf/ (default plant): rows and crops");
  r->add_option("--out", o->out, "report folder (default: BAG's name + _report)");
  r->add_flag("--json", o->json, "print report.json on stdout");
  r->callback([o]() { bagReport(*o); });
}

}  // namespace cli
}  // namespace agri_machine_stack
