#include "agri_machine_stack/ros/seedbed_quality_node.hpp"

#include <sensor_msgs/Range.h>

#include <cmath>

#include "agri_machine_stack/SeedbedQuality.h"
#include "agri_machine_stack/quality/seedbed_indices.hpp"
#include "agri_machine_stack/ros/param_reader.hpp"
#include "agri_machine_stack/ros/quality_ros_converter.hpp"

namespace agri_machine_stack {
namespace ros_io {

SeedbedQualityNode::SeedbedQualityNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
  ParamReader p(pnh);
  max_lines_ = static_cast<size_t>(p.number("profile_lines", 10, 1, 1e5));
  max_depths_ = static_cast<size_t>(p.number("depth_readings", 50, 2, 1e6));
  const double rate = p.number("rate", 1.0, 0.05, 100.0);
  subs_.push_back(nh_.subscribe<sensor_msgs::LaserScan>("seedbed/profile", 20, [this](const sensor_msgs::LaserScan::ConstPtr& m) {
    try {
      pending_lines_.push_back(profileFromScan(*m, nh_.resolveName("seedbed/profile")));
    } catch (const std::invalid_argument& e) {
      pending_problems_.push_back(e.what());
    }
  }));
  subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>("seedbed/profile_cloud", 20, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
    try {
      pending_lines_.push_back(profileFromCloud(*m, nh_.resolveName("seedbed/profile_cloud")));
    } catch (const std::invalid_argument& e) {
      pending_problems_.push_back(e.what());
    }
  }));
  subs_.push_back(nh_.subscribe<StrawCounts>("seedbed/straw", 5, [this](const StrawCounts::ConstPtr& m) { straw_ = *m; }));
  subs_.push_back(nh_.subscribe<sensor_msgs::Range>("seedbed/tillage_depth", 100, [this](const sensor_msgs::Range::ConstPtr& m) {
    if (std::isfinite(m->range)) {
      pending_depths_.push_back(m->range);
    } else {
      pending_problems_.push_back("dropped a non-finite depth on " + nh_.resolveName("seedbed/tillage_depth"));
    }
  }));
  pub_ = nh_.advertise<SeedbedQuality>("seedbed/quality", 10);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &SeedbedQualityNode::onTimer, this);
}

void SeedbedQualityNode::onTimer(const ros::TimerEvent&) {
  for (const auto& p : pending_problems_) ROS_WARN_THROTTLE(2.0, "seedbed_quality: %s", p.c_str());
  pending_problems_.clear();
  for (auto& l : pending_lines_) lines_.push_back(std::move(l));
  pending_lines_.clear();
  while (lines_.size() > max_lines_) lines_.pop_front();
  for (double d : pending_depths_) depths_.push_back(d);
  pending_depths_.clear();
  while (depths_.size() > max_depths_) depths_.pop_front();
  SeedbedQuality q;
  q.header.stamp = ros::Time::now();
  size_t points = 0;
  for (const auto& l : lines_) points += l.size();
  if (points >= 2) {
    q.flatness_mm = 1000.0 * quality::seedbedFlatness({lines_.begin(), lines_.end()});
    q.profile_lines = static_cast<uint32_t>(lines_.size());
  }
  if (straw_) {
    try {
      size_t used = 0;
      q.straw_cleaning_rate_percent = quality::strawCleaningRate(straw_->before, straw_->after, &used);
      q.straw_bins = static_cast<uint32_t>(used);
    } catch (const quality::QualityError& e) {
      ROS_WARN_THROTTLE(5.0, "seedbed_quality: %s on %s", e.what(), nh_.resolveName("seedbed/straw").c_str());
    }
  }
  if (depths_.size() >= 2) {
    const std::vector<double> d(depths_.begin(), depths_.end());
    const auto b = quality::bandStats(d, -1e9, 1e9);
    q.tillage_depth_mean = b.mean;
    q.tillage_depth_sd = b.sd;
    if (b.mean > 0.0) q.depth_stability_percent = quality::depthStability(d);
    q.depth_readings = static_cast<uint32_t>(d.size());
  }
  pub_.publish(q);
}

}  // namespace ros_io
}  // namespace agri_machine_stack
