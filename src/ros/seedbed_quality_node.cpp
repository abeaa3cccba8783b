#include "agri_machine_stack/ros/seedbed_quality_node.hpp"

#include <sensor_msgs/Range.h>

#include <cmath>

#include "agri_machine_stack/SeedbedQuality.h"
#include "agri_machine_stack/ros/param_reader.hpp"
#include "agri_machine_stack/ros/quality_ros_converter.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

SeedbedQualityNode::SeedbedQualityNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      monitor_(static_cast<size_t>(ParamReader(pnh).number("profile_lines", 10, 1, 1e5)),
               static_cast<size_t>(ParamReader(pnh).number("depth_readings", 50, 2, 1e6))) {
  ParamReader p(pnh);
  const double rate = p.number("rate", 1.0, 0.05, 100.0);
  // Queues deep enough for a replay at 100 times real time; what is received is counted for
  // the replay's report.
  const auto queue = static_cast<uint32_t>(p.number("input_queue", 1000, 1, 1e6));
  const size_t n_scan = received_.add(nh_.resolveName("seedbed/profile"));
  const size_t n_cloud = received_.add(nh_.resolveName("seedbed/profile_cloud"));
  const size_t n_straw = received_.add(nh_.resolveName("seedbed/straw"));
  const size_t n_depth = received_.add(nh_.resolveName("seedbed/tillage_depth"));
  subs_.push_back(nh_.subscribe<sensor_msgs::LaserScan>(
      "seedbed/profile", queue, [this, n_scan](const sensor_msgs::LaserScan::ConstPtr& m) {
        received_.count(n_scan, m->header.stamp);
        try {
          pending_lines_.push_back(profileFromScan(*m, nh_.resolveName("seedbed/profile")));
        } catch (const std::invalid_argument& e) {
          pending_problems_.push_back(e.what());
        }
      }));
  subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>(
      "seedbed/profile_cloud", queue, [this, n_cloud](const sensor_msgs::PointCloud2::ConstPtr& m) {
        received_.count(n_cloud, m->header.stamp);
        try {
          pending_lines_.push_back(profileFromCloud(*m, nh_.resolveName("seedbed/profile_cloud")));
        } catch (const std::invalid_argument& e) {
          pending_problems_.push_back(e.what());
        }
      }));
  subs_.push_back(nh_.subscribe<StrawCounts>("seedbed/straw", queue,
                                             [this, n_straw](const StrawCounts::ConstPtr& m) {
                                               received_.count(n_straw, m->header.stamp);
                                               straw_ = *m;
                                             }));
  subs_.push_back(nh_.subscribe<sensor_msgs::Range>(
      "seedbed/tillage_depth", queue, [this, n_depth](const sensor_msgs::Range::ConstPtr& m) {
        received_.count(n_depth, m->header.stamp);
        if (std::isfinite(m->range)) {
          pending_depths_.push_back(m->range);
        } else {
          pending_problems_.push_back("dropped a non-finite depth on " +
                                      nh_.resolveName("seedbed/tillage_depth"));
        }
      }));
  pub_ = nh_.advertise<SeedbedQuality>("seedbed/quality", 10);
  received_.advertise(nh_);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &SeedbedQualityNode::onTimer, this);
}

void SeedbedQualityNode::onTimer(const ros::TimerEvent&) {
  for (const auto& p : pending_problems_) ROS_WARN_THROTTLE(2.0, "seedbed_quality: %s", p.c_str());
  pending_problems_.clear();
  for (auto& l : pending_lines_) monitor_.addLine(std::move(l));
  pending_lines_.clear();
  for (double d : pending_depths_) monitor_.addDepth(d);
  pending_depths_.clear();
  if (straw_) {
    monitor_.setStraw(straw_->before, straw_->after);
    straw_.reset();
  }
  std::string problem;
  const quality::SeedbedFigures f = monitor_.figures(&problem);
  if (!problem.empty()) {
    ROS_WARN_THROTTLE(5.0, "seedbed_quality: %s on %s", problem.c_str(),
                      nh_.resolveName("seedbed/straw").c_str());
  }
  SeedbedQuality q = toSeedbedQuality(f);
  q.header.stamp = ros::Time::now();
  pub_.publish(q);
  received_.publish();
}

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
