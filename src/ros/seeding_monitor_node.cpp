#include "agri_machine_stack/ros/seeding_monitor_node.hpp"

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>

#include <cmath>

#include "agri_machine_stack/SeedDrop.h"
#include "agri_machine_stack/SeedSpacing.h"
#include "agri_machine_stack/SeedingUniformity.h"
#include "agri_machine_stack/machine/machine_description.hpp"
#include "agri_machine_stack/ros/guidance_ros_converter.hpp"
#include "agri_machine_stack/ros/param_reader.hpp"
#include "agri_machine_stack/ros/quality_ros_converter.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

std::vector<quality::MonitorRowConfig> planterRows(const ros::NodeHandle& nh,
                                                   const ros::NodeHandle& pnh) {
  ParamReader p(pnh);
  const std::string param = p.text("implement_description", "implement/robot_description");
  const auto impl =
      machine::parseImplement(urdfParam(nh, param), "parameter " + nh.resolveName(param));
  if (impl.row_units.empty()) {
    throw ParamError("parameter " + nh.resolveName(param) +
                     ": the implement has no row units (seed_<n> links)");
  }
  const auto spacing = p.numberMap("nominal_spacing");
  std::vector<quality::MonitorRowConfig> rows;
  for (const auto& r : impl.row_units) {
    auto it = spacing.find(r.crop);
    if (it == spacing.end() || !(it->second > 0.0)) {
      throw ParamError("parameter " + p.fullName("nominal_spacing") +
                       ": needs a spacing > 0 m for crop \"" + r.crop + "\" (row " +
                       std::to_string(r.row) + ")");
    }
    rows.push_back({r.row, r.crop, it->second});
  }
  return rows;
}

SeedingMonitorNode::SeedingMonitorNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), health_(2.0), diag_(nh, pnh) {
  ParamReader p(pnh);
  quality::MonitorConfig cfg;
  cfg.rows = planterRows(nh, pnh);
  cfg.debounce = p.number("debounce", 0.003, 0.0, 1.0);
  cfg.reorder_window = p.number("reorder_window", 0.5, 0.0, 30.0);
  cfg.window_spacings = static_cast<size_t>(p.number("window_spacings", 100, 2, 1e6));
  cfg.stop_speed = p.number("stop_speed", 0.05, 0.0, 5.0);
  cfg.blocked_distance = p.number("blocked_distance", 2.0, 0.1, 1000.0);
  cfg.input_timeout = p.number("input_timeout", 5.0, 0.0, 3600.0);
  singulation_alarm_ = p.number("singulation_alarm", 85.0, 0.0, 100.0);
  alarm_min_spacings_ = static_cast<size_t>(p.number("alarm_min_spacings", 20, 1, 1e6));
  const double rate = p.number("rate", 2.0, 0.1, 100.0);
  monitor_ = std::make_unique<quality::SeedingMonitor>(cfg);
  std::vector<int> row_ids;
  for (const auto& r : cfg.rows) row_ids.push_back(r.row);
  row_sections_ = rowSections(p, row_ids);
  health_ = TimerHealth(rate);
  // Queues deep enough that a replay at 100 times real time loses nothing (README, "Replaying a
  // field trial"); what is received is counted for the replay's report.
  const auto drop_queue = static_cast<uint32_t>(p.number("seed_drop_queue", 10000, 1, 1e6));
  const auto speed_queue = static_cast<uint32_t>(p.number("speed_queue", 1000, 1, 1e6));
  const size_t n_drops = received_.add(nh_.resolveName("seed_drops"));
  const size_t n_odom = received_.add(nh_.resolveName("implement/odom"));
  const size_t n_speed = received_.add(nh_.resolveName("ground_speed"));
  subs_.push_back(nh_.subscribe<SeedDrop>(
      "seed_drops", drop_queue, [this, n_drops](const SeedDrop::ConstPtr& m) {
        received_.count(n_drops, m->header.stamp);
        drops_.push_back({static_cast<int>(m->row), m->sensor_time.toSec()});
      }));
  subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(
      "implement/odom", speed_queue, [this, n_odom](const nav_msgs::Odometry::ConstPtr& m) {
        received_.count(n_odom, m->header.stamp);
        speeds_.emplace_back(m->header.stamp.toSec(), m->twist.twist.linear.x);
      }));
  subs_.push_back(nh_.subscribe<geometry_msgs::TwistStamped>(
      "ground_speed", speed_queue, [this, n_speed](const geometry_msgs::TwistStamped::ConstPtr& m) {
        received_.count(n_speed, m->header.stamp);
        speeds_.emplace_back(m->header.stamp.toSec(), m->twist.linear.x);
      }));
  subs_.push_back(nh_.subscribe<SectionStates>(
      "guidance/sections", 20,
      [this](const SectionStates::ConstPtr& m) { sections_.push_back(*m); }));
  uniformity_pub_ = nh_.advertise<SeedingUniformity>("seeding/uniformity", 10);
  spacing_pub_ = nh_.advertise<SeedSpacing>("seeding/spacings", 10000);
  received_.advertise(nh_);
  diag_.setHardwareID("seeding_monitor");
  diag_.add("seeding", this, &SeedingMonitorNode::diagnose);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &SeedingMonitorNode::onTimer, this);
}

void SeedingMonitorNode::note(const std::string& what) {
  problems_.note(what);
  ROS_WARN_THROTTLE(2.0, "seeding_monitor: %s", what.c_str());
}

void SeedingMonitorNode::onTimer(const ros::TimerEvent& e) {
  health_.tick(e);
  const double now = ros::Time::now().toSec();
  if (last_now_ >= 0.0 && now < last_now_) {
    monitor_->reset();
    note("time jumped backwards: the monitor restarted");
  }
  last_now_ = now;
  if ((ros::Time::now() - last_type_check_).toSec() > 2.0 || last_type_check_.isZero()) {
    last_type_check_ = ros::Time::now();
    type_problems_.clear();
    for (const auto& t :
         {std::make_pair(std::string("seed_drops"), std::string("agri_machine_stack/SeedDrop")),
          std::make_pair(std::string("implement/odom"), std::string("nav_msgs/Odometry")),
          std::make_pair(std::string("ground_speed"), std::string("geometry_msgs/TwistStamped"))}) {
      const std::string p = checkTopicType(nh_.resolveName(t.first), t.second);
      if (!p.empty()) {
        type_problems_.push_back(p);
        ROS_ERROR_THROTTLE(10.0, "seeding_monitor: %s", p.c_str());
      }
    }
  }
  std::sort(speeds_.begin(), speeds_.end());
  for (const auto& s : speeds_) {
    std::string why;
    if (!monitor_->addSpeed(s.first, s.second, why))
      note(why + " (on " + nh_.resolveName("implement/odom") + " or " +
           nh_.resolveName("ground_speed") + ")");
  }
  speeds_.clear();
  for (const auto& m : sections_) {
    for (const auto& kv : rowStates(m, row_sections_)) {
      std::string why;
      if (!monitor_->setRowActive(kv.first, m.header.stamp.toSec(), kv.second, why))
        note(why + " on " + nh_.resolveName("guidance/sections"));
    }
  }
  sections_.clear();
  for (const auto& d : drops_) {
    std::string why;
    if (!monitor_->addDrop(d.row, d.t, why)) note(why + " on " + nh_.resolveName("seed_drops"));
  }
  drops_.clear();
  if (!monitor_->hasSpeed() && monitor_->pendingCount() > 0) {
    note("no ground speed on " + nh_.resolveName("implement/odom") + " or " +
         nh_.resolveName("ground_speed") + ": " + std::to_string(monitor_->pendingCount()) +
         " drops waiting");
  }
  std::vector<std::string> rejected;
  const auto spacings = monitor_->process(now, false, rejected);
  for (const auto& r : rejected) note(r + " on " + nh_.resolveName("seed_drops"));
  const auto status = monitor_->status(now);
  for (const auto& s : spacings) {
    SeedSpacing m;
    m.header.stamp = ros::Time(s.time);
    m.row = static_cast<uint32_t>(s.row);
    m.spacing = s.spacing;
    for (const auto& st : status) {
      if (st.config.row == s.row) m.nominal_spacing = st.config.nominal_spacing;
    }
    spacing_pub_.publish(m);
  }
  SeedingUniformity u;
  u.header.stamp = ros::Time::now();
  u.ground_speed = monitor_->latestSpeed();
  alarms_.clear();
  for (const auto& s : status) {
    u.rows.push_back(toRowUniformity(s));
    if (s.blocked && monitor_->latestSpeed() > 0.3) {
      alarms_.push_back("row " + std::to_string(s.config.row) + " blocked: no seed for " +
                        std::to_string(s.distance_since_seed) + " m");
    }
    if (s.active && s.window.count >= alarm_min_spacings_ &&
        s.window.singulation < singulation_alarm_) {
      alarms_.push_back("row " + std::to_string(s.config.row) + " singulation " +
                        std::to_string(s.window.singulation) + " % below " +
                        std::to_string(singulation_alarm_) + " %");
    }
  }
  u.window = toSpacingFigures(monitor_->windowAll());
  u.cumulative = toSpacingFigures(monitor_->cumulativeAll());
  u.rejected_drops = static_cast<uint32_t>(monitor_->rejectedCount());
  uniformity_pub_.publish(u);
  received_.publish();
  diag_.update();
}

void SeedingMonitorNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  using diagnostic_msgs::DiagnosticStatus;
  // Everything that is wrong is said: wrong topic types (ERROR), then alarms and rejected or
  // dropped input (WARN).
  std::vector<std::string> parts(type_problems_.begin(), type_problems_.end());
  parts.insert(parts.end(), alarms_.begin(), alarms_.end());
  if (problems_.any()) parts.push_back(problems_.text());
  std::string text;
  for (const auto& p : parts) text += (text.empty() ? "" : "; ") + p;
  if (!type_problems_.empty()) {
    stat.summary(DiagnosticStatus::ERROR, text);
  } else if (!parts.empty()) {
    stat.summary(DiagnosticStatus::WARN, text);
  } else if (health_.missed() > missed_seen_) {
    stat.summaryf(DiagnosticStatus::WARN, "timer missed its %.1f Hz rate", health_.rate());
  } else {
    stat.summary(DiagnosticStatus::OK, "seeding");
  }
  const auto all = monitor_->cumulativeAll();
  stat.add("spacings", all.count);
  stat.add("singulation_percent", all.singulation);
  stat.add("rejected_drops", monitor_->rejectedCount());
  problems_.clear();
  missed_seen_ = health_.missed();
}

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
