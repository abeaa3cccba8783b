#include "agri_machine_stack/ros/field_trial_report_node.hpp"

#include <algorithm>

#include "agri_machine_stack/SeedSpacing.h"
#include "agri_machine_stack/quality/trial_report.hpp"
#include "agri_machine_stack/ros/param_reader.hpp"
#include "agri_machine_stack/ros/quality_ros_converter.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

FieldTrialReportNode::FieldTrialReportNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), diag_(nh, pnh) {
  ParamReader p(pnh);
  output_dir_ = p.text("output_dir", "field_trial_report");
  bag_ = p.text("bag", "(live)");
  end_margin_ = p.number("end_margin", 3.0, 0.0, 3600.0);
  end_timeout_ = p.number("end_timeout", 20.0, 0.1, 3600.0);
  subs_.push_back(nh_.subscribe<SeedSpacing>("seeding/spacings", 100000,
                                             [this](const SeedSpacing::ConstPtr& m) {
                                               auto& r = rows_[static_cast<int>(m->row)];
                                               r.nominal = m->nominal_spacing;
                                               r.spacings.push_back(m->spacing);
                                             }));
  subs_.push_back(nh_.subscribe<SeedingUniformity>(
      "seeding/uniformity", 100, [this](const SeedingUniformity::ConstPtr& m) {
        last_uniformity_ = *m;
        along_.emplace_back(m->header.stamp.toSec(), *m);
      }));
  subs_.push_back(nh_.subscribe<SeedbedQuality>(
      "seedbed/quality", 100, [this](const SeedbedQuality::ConstPtr& m) { last_seedbed_ = *m; }));
  subs_.push_back(nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.level != diagnostic_msgs::DiagnosticStatus::OK &&
              s.name.find("seeding") != std::string::npos) {
            monitor_warnings_[s.name] = s.message;
            ++monitor_warning_counts_[s.name];
          }
        }
      }));
  // The bag's index after the subscriptions: what the monitors publish meanwhile waits in
  // the queues (an hour-long bag takes a few seconds to index).
  if (bag_ != "(live)") {
    std::map<std::string, std::string> remaps;
    const std::string remap_text = p.text("bag_remaps", "none");
    try {
      if (remap_text != "none") remaps = parseRemaps(remap_text);
    } catch (const std::invalid_argument& e) {
      throw ParamError("parameter " + p.fullName("bag_remaps") + ": " + e.what());
    }
    try {
      index_ = indexTrialBag(bag_, remaps, ledger_);
    } catch (const std::runtime_error& e) {
      throw ParamError("parameter " + p.fullName("bag") + ": " + e.what());
    }
    ROS_INFO("field_trial_report: %zu messages in %s, bag time %.3f to %.3f s", index_->messages,
             bag_.c_str(), index_->start, index_->end);
    subs_.push_back(nh_.subscribe<ReceivedCounts>(
        "replay/received", 100, [this](const ReceivedCounts::ConstPtr& m) {
          const size_t n = std::min({m->topics.size(), m->received.size(), m->last_stamp.size()});
          for (size_t i = 0; i < n; ++i) {
            ledger_.setReceived(m->node, m->topics[i], static_cast<size_t>(m->received[i]),
                                static_cast<int64_t>(m->last_stamp[i].toNSec()));
          }
          monitor_stamps_[m->node] = m->header.stamp;
        }));
    diag_.setHardwareID("field_trial_report");
    diag_.add("replay", this, &FieldTrialReportNode::diagnose);
    check_ = nh_.createWallTimer(ros::WallDuration(0.1), &FieldTrialReportNode::onCheck, this);
  }
}

FieldTrialReportNode::~FieldTrialReportNode() {
  try {
    write();
  } catch (const std::exception& e) {
    std::cerr << "field_trial_report: " << e.what() << "\n";
  }
}

void FieldTrialReportNode::onCheck(const ros::WallTimerEvent&) {
  diag_.update();
  if (written_) return;
  const std::string lost = lostSoFar();
  if (!lost.empty()) ROS_WARN_THROTTLE(2.0, "field_trial_report: %s", lost.c_str());
  // The replay has ended for the monitors when the clock has passed the bag's end by the
  // margin and each monitor has counted (and processed) at a time past it.
  const double end = index_->end + end_margin_;
  const ros::WallTime wall = ros::WallTime::now();
  const double clock = ros::Time::now().toSec();
  if (clock != last_clock_ || last_clock_change_.isZero()) {
    last_clock_ = clock;
    last_clock_change_ = wall;
  }
  if (clock < end) {
    // A clock that stands still before the bag's end (the player stopped or never ran) must
    // not hang the replay: the report is written with what came, and says why.
    if ((wall - last_clock_change_).toSec() < end_timeout_) return;
    warnings_.insert("the clock stood at " + std::to_string(clock) + " s for " +
                     std::to_string(end_timeout_) + " s, before the bag's end at " +
                     std::to_string(index_->end) + " s: the replay stopped early");
    write();
    ros::shutdown();
    return;
  }
  if (!past_end_) past_end_ = wall;
  bool caught_up = !monitor_stamps_.empty();
  for (const auto& kv : monitor_stamps_) caught_up = caught_up && kv.second.toSec() >= end;
  if (caught_up && !caught_up_) caught_up_ = wall;
  // Half a second more for the spacings and figures still on their way to us.
  const bool done = caught_up_ && (wall - *caught_up_).toSec() >= 0.5;
  if (!done && (wall - *past_end_).toSec() < end_timeout_) return;
  if (!done) {
    std::string late;
    for (const auto& kv : monitor_stamps_) {
      if (kv.second.toSec() < end) late += (late.empty() ? "" : ", ") + kv.first;
    }
    warnings_.insert(monitor_stamps_.empty()
                         ? "no monitor reported its received counts (replay/received)"
                         : "the monitors " + late + " had not counted past the bag's end " +
                               std::to_string(end_timeout_) + " s after it");
  }
  write();
  ros::shutdown();
}

std::string FieldTrialReportNode::lostSoFar() const {
  std::string lost;
  for (const auto& kv : ledger_.counts()) {
    const size_t n = ledger_.lostSoFar(kv.first);
    if (n > 0) {
      lost += (lost.empty() ? "" : "; ") + std::to_string(n) + " of " +
              std::to_string(kv.second.in_bag) + " on " + kv.first;
    }
  }
  return lost.empty() ? lost
                      : "messages lost so far: " + lost +
                            " (the report leaves them out; replay slower, or use agri bag report)";
}

void FieldTrialReportNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  using diagnostic_msgs::DiagnosticStatus;
  for (const auto& kv : ledger_.counts()) {
    stat.add(kv.first + " received", kv.second.received);
    stat.add(kv.first + " in the bag", kv.second.in_bag);
  }
  const std::string lost = lostSoFar();
  if (lost.empty()) {
    stat.summary(DiagnosticStatus::OK, "nothing lost so far");
  } else {
    stat.summary(DiagnosticStatus::WARN, lost);
  }
}

void FieldTrialReportNode::write() {
  if (written_) return;
  written_ = true;
  quality::TrialReport r;
  r.bag = bag_;
  for (const auto& kv : rows_)
    r.rows[kv.first] = {kv.second.crop, kv.second.nominal, kv.second.spacings};
  if (last_uniformity_) {
    for (const auto& u : last_uniformity_->rows) {
      auto& d = r.rows[static_cast<int>(u.row)];
      d.crop = u.crop;
      d.nominal = u.nominal_spacing;
    }
  }
  for (const auto& a : along_) {
    const auto& w = a.second.window;
    r.along.push_back({a.first, w.qualified_index, w.multiple_index, w.miss_index, w.count});
  }
  if (last_seedbed_) r.seedbed = fromSeedbedQuality(*last_seedbed_);
  r.warnings = warnings_;
  if (index_) r.messages = ledger_.counts();
  if (rows_.empty()) {
    r.warnings.insert("no seed spacings were measured (no seed drops on " +
                      nh_.resolveName("seed_drops") + " or no ground speed)");
  }
  for (const auto& kv : monitor_warnings_) {
    r.warnings.insert(kv.first + " (" + std::to_string(monitor_warning_counts_[kv.first]) +
                      " non-OK reports), last: " + kv.second);
  }
  r.write(output_dir_);
  std::cerr << "field_trial_report: wrote " << output_dir_ << "/report.md\n";
}

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
