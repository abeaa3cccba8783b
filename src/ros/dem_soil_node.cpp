#include "agri_machine_stack/ros/dem_soil_node.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/quality/seedbed_indices.hpp"
#include "agri_machine_stack/ros/dem_ros_converter.hpp"
#include "agri_machine_stack/ros/param_reader.hpp"
#include "agri_machine_stack/ros/run_node.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

DemSoilNode::DemSoilNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), diag_(nh, pnh) {
  ParamReader p(pnh);
  const std::string scenario = p.text("scenario", "");
  if (scenario.empty())
    throw ParamError(p.fullName("scenario") +
                     ": required (a soil-bin scenario, config/dem/*_node.yaml)");
  const std::string desc = p.text("implement_description", "implement/robot_description");
  rotor_link_ = p.text("rotor_link", "rotor_1");
  odom_frame_ = p.text("odom_frame", "odom");
  implement_frame_ = p.text("implement_frame", "implement");
  bin_frame_ = p.text("bin_frame", "soil_bin");
  step_ns_ = std::llround(p.number("clock_step", 0.02, 1e-4, 1.0) * 1e9);
  clock_ns_ = std::llround(p.number("start_time", 1.0, 1e-3, 1e6) * 1e9);
  tf_timeout_ = p.number("tf_timeout", 30.0, 0.1, 3600.0);
  start_timeout_ = p.number("start_timeout", 30.0, 0.1, 3600.0);
  publish_every_ = static_cast<long>(p.number("publish_every", 1, 1, 1e6));
  const double markers = p.number("marker_particles", 2000, 0, 1e8);
  dir_ = p.text("output_dir", "");
  checkpoint_every_ = p.number("checkpoint_every", 0.05, 0.0, 1e6);
  resume_ = p.flag("resume", false);
  stop_after_ = p.number("stop_after", 0.0, 0.0, 1e6);
  linger_ = p.number("linger", 2.0, 0.0, 1e3);
  const double wall_rate = p.number("wall_rate", 200.0, 1.0, 1e4);
  readSeedingParams(nh, pnh);
  dem::SoilBinConfig cfg;
  try {
    cfg = dem::loadSoilBinConfig(scenario);
    dem::requireToolFromOutside(cfg);
  } catch (const dem::DemError& e) {
    throw ParamError(p.fullName("scenario") + ": " + e.what());
  }
  if (seed_row_ > 0 && !cfg.seeding) {
    throw ParamError(p.fullName("seed_row") + " = " + std::to_string(seed_row_) +
                     ": the scenario " + scenario +
                     " has no seeding section (seed diameter and density) to drop the seeds with");
  }
  // Blade shapes, tip radius and phases from the implement URDF (package:// meshes resolve
  // against mesh_root, by default two folders above the scenario: <package>/config/dem/).
  cfg.urdf_rotor =
      dem::SoilBinConfig::UrdfRotor{urdfParam(nh, desc), nh.resolveName(desc), rotor_link_,
                                    p.text("mesh_root", cfg.folder + "/../..")};
  if (dir_.empty()) dir_ = cfg.dir;
  cfg.dir = dir_;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec)
    throw ParamError(p.fullName("output_dir") + ": cannot create " + dir_ + " (" + ec.message() +
                     ")");
  wall0_ = std::chrono::steady_clock::now();
  try {
    run_ = std::make_unique<dem::SoilBinRun>(cfg);
  } catch (const dem::DemError& e) {
    throw ParamError(p.fullName("rotor_link") + " / " + p.fullName("scenario") + ": " + e.what());
  }
  bool sim_time = false;
  if (!ros::param::get("/use_sim_time", sim_time) || !sim_time) {
    throw ParamError(
        "/use_sim_time must be true: dem_soil_node owns /clock (sim_vrt_soil_bin.launch sets it)");
  }
  const bool resuming = resume_ && readNodeState();
  if (resume_ && !resuming) {
    ROS_WARN("dem_soil: resume is set but %s/node.ckpt does not exist; starting a new pass",
             dir_.c_str());
  }
  run_->prepare();
  run_->writeBefore(dir_);
  dem_t0_ = run_->passStart();
  dem_resumed_at_ = dem_t0_;
  dem::PassStart start;
  start.x = run_->rotor().x0;
  start.y = run_->rotor().y;
  start.mean_surface = run_->meanSurface();
  start.rotation = run_->rotor().mesh->pose().linear();
  start.axis = run_->rotor().axis;
  tracker_ = std::make_unique<dem::PassTracker>(start);
  dem::SoilPass::Options po;
  po.dir = dir_;
  po.checkpoint_every_s = 0.0;  // the node's own checkpoints hold the tracker's state too
  po.vtk_frames = cfg.vtk_frames;
  po.progress_s = cfg.progress_s;
  po.progress = [](const std::string& line) { ROS_INFO("dem_soil: %s", line.c_str()); };
  pass_ = std::make_unique<dem::SoilPass>(
      *run_,
      [this](double t) {
        const dem::ToolPoseFollower& f = tracker_->follower();
        run_->rotor().setPose(f.poseAt(t), f.linear(), f.angular());
      },
      po);
  if (resuming && phase_ == Phase::kPass) {
    try {
      tracker_->resume(resume_samples_, resume_next_tick_ns_);
    } catch (const dem::DemError& e) {
      throw ParamError(dir_ + "/node_state.json: " + e.what());
    }
  }
  if (resuming) {
    restoreEngine();
  } else {
    pass_->begin();
  }
  const size_t n = run_->sim().particles().size();
  marker_every_ =
      markers > 0 ? std::max<size_t>(1, static_cast<size_t>(std::ceil(n / markers))) : 0;
  next_ckpt_ = run_->sim().time() + checkpoint_every_;

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("soil/surface", 2);
  heightmap_pub_ = nh_.advertise<Heightmap>("soil/heightmap", 2);
  profile_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("soil/profile", 200);
  straw_pub_ = nh_.advertise<StrawCounts>("soil/straw", 10);
  wrench_pub_ = nh_.advertise<geometry_msgs::WrenchStamped>("soil/tool_wrench", 50);
  power_pub_ = nh_.advertise<ToolPower>("soil/tool_power", 50);
  clods_pub_ = nh_.advertise<ClodSizes>("soil/clods", 2);
  marker_pub_ = nh_.advertise<visualization_msgs::Marker>("soil/markers", 2);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  diag_.setHardwareID("dem_soil_bin");
  diag_.add("soil bin", this, &DemSoilNode::diagnose);
  ROS_INFO("dem_soil: %zu particles settled; the pass follows %s in tf (clock step %.3f s)", n,
           rotor_link_.c_str(), step_ns_ * 1e-9);
  publishClock();
  waiting_since_ = std::chrono::steady_clock::now();
  timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / wall_rate), &DemSoilNode::onTick, this);
}

DemSoilNode::~DemSoilNode() {
  // Not after a failure: the state then may be the bad one (the last periodic one is kept).
  if (!failed_ && pass_ && (phase_ == Phase::kPass || phase_ == Phase::kLanding) &&
      tracker_->follower().ready())
    saveNodeCheckpoint("shutdown", clock_ns_);
}

void DemSoilNode::fail(const std::string& why) {
  failed_ = true;
  phase_ = Phase::kDone;
  stopNode(why);
}

ros::Time DemSoilNode::clockTime() const {
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(clock_ns_));
  return t;
}

void DemSoilNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = clockTime();
  clock_pub_.publish(c);
  last_clock_sent_ = std::chrono::steady_clock::now();
}

void DemSoilNode::publishBinFrame(const ros::Time& t) {
  geometry_msgs::TransformStamped tf = tf2::eigenToTransform(tracker_->binFromOdom().inverse());
  tf.header.stamp = t;
  tf.header.frame_id = odom_frame_;
  tf.child_frame_id = bin_frame_;
  static_tf_.sendTransform(tf);
}

bool DemSoilNode::sampleRotor() {
  const ros::Time t = clockTime();
  if (!tf_buffer_.canTransform(odom_frame_, rotor_link_, t)) return false;
  const Eigen::Isometry3d odom_rotor =
      tf2::transformToEigen(tf_buffer_.lookupTransform(odom_frame_, rotor_link_, t));
  if (!tracker_->sawRotor()) first_transform_wall_ = std::chrono::steady_clock::now();
  auto implementYaw = [&]() {  // the bin's x runs along the implement's heading
    try {
      const Eigen::Isometry3d oi =
          tf2::transformToEigen(tf_buffer_.lookupTransform(odom_frame_, implement_frame_, t));
      return std::atan2(oi.linear()(1, 0), oi.linear()(0, 0));
    } catch (const tf2::TransformException& e) {
      ROS_WARN("dem_soil: no %s -> %s at the first sample (%s); the bin is laid along %s x",
               odom_frame_.c_str(), implement_frame_.c_str(), e.what(), odom_frame_.c_str());
      return 0.0;
    }
  };
  const dem::PassTracker::Event ev =
      tracker_->add(static_cast<int64_t>(t.toNSec()), odom_rotor, implementYaw);
  if (ev == dem::PassTracker::Event::kStill || ev == dem::PassTracker::Event::kMoving) {
    if (secondsSince(first_transform_wall_) > start_timeout_) {
      char why[400];
      std::snprintf(why, sizeof why,
                    "dem_soil: %s has stood still in tf for %.1f s of wall time (start_timeout), "
                    "up to t = %.3f s: is a driver publishing cmd_vel to tractor_kinematics_node?",
                    rotor_link_.c_str(), start_timeout_, t.toSec());
      fail(why);
      return true;
    }
    if (ev == dem::PassTracker::Event::kStill && tracker_->sawRotor()) {
      ROS_INFO_THROTTLE(
          5.0, "dem_soil: %s stands still at t = %.3f s; the pass starts when it moves (cmd_vel?)",
          rotor_link_.c_str(), t.toSec());
    }
    return true;
  }
  if (ev == dem::PassTracker::Event::kStarted) publishBinFrame(t);
  const dem::ToolPoseFollower& f = tracker_->follower();
  ROS_DEBUG("dem_soil: rotor at %.4f %.4f %.4f m, v = %.3f m/s, w = %.3f rad/s",
            f.lastPose().translation().x(), f.lastPose().translation().y(),
            f.lastPose().translation().z(), f.linear().x(), f.angular().z());
  return true;
}

bool DemSoilNode::stepDemTo(int64_t clock_ns) {
  const double target = dem_t0_ + tracker_->passSeconds(clock_ns);
  if (phase_ != Phase::kPass && phase_ != Phase::kLanding) {  // seeding: no rotor any more
    dem::Simulation& sim = run_->sim();
    try {
      while (sim.time() + 0.5 * sim.dt() < target) sim.step();
    } catch (const dem::DemError& e) {
      fail(std::string("dem_soil: ") + e.what());
      return false;
    }
    return true;
  }
  dem::ToolLoad load;
  try {
    load = pass_->advanceTo(target);
  } catch (const dem::DemError& e) {
    fail(std::string("dem_soil: ") + e.what() + "; the last good checkpoint is " + dir_ +
         "/node.ckpt");
    return false;
  }
  if (load.steps == 0) return true;
  ros::Time stamp;
  stamp.fromNSec(static_cast<uint64_t>(clock_ns));
  wrench_pub_.publish(toWrench(load.force, load.moment, stamp, bin_frame_));
  ToolPower tp;
  tp.header.stamp = stamp;
  tp.header.frame_id = rotor_link_;
  tp.axis_torque_nm = load.axis_torque;
  tp.power_w = load.power;
  tp.duration_s = static_cast<double>(load.steps) * run_->sim().dt();
  power_pub_.publish(tp);
  return true;
}

void DemSoilNode::publishLive(const ros::Time& stamp) {
  const dem::Heightmap h = run_->surface(run_->config().surface_max_speed);
  cloud_pub_.publish(toSurfaceCloud(h, stamp, bin_frame_));
  heightmap_pub_.publish(toHeightmapMsg(h, stamp, bin_frame_));
  // Straw of the boxes the rotor has left behind (its tip circle clear of the box).
  const double x_rotor = run_->rotor().mesh->pose().translation().x() - run_->rotor().radius;
  std::vector<double> before, after;
  const auto now = run_->strawNow();
  for (size_t k = 0; k < run_->boxes().size(); ++k) {
    if (run_->boxes()[k].x1 > x_rotor) break;
    before.push_back(run_->strawBefore()[k]);
    after.push_back(now[k]);
  }
  if (!before.empty()) straw_pub_.publish(toStrawCounts(before, after, stamp, bin_frame_));
  if (marker_every_ > 0) {
    const int straw = run_->config().has_straw ? run_->materials().index("straw") : -1;
    marker_pub_.publish(toParticleMarker(run_->sim(), marker_every_, straw, stamp, bin_frame_));
  }
}

void DemSoilNode::onTick(const ros::WallTimerEvent&) {
  const double t_next = (clock_ns_ + step_ns_) * 1e-9;
  if (phase_ == Phase::kPass) {
    if (!sampleRotor()) {
      if (!tracker_->sawRotor() && !tracker_->follower().ready() &&
          secondsSince(std::max(waiting_since_, last_nudge_)) > 1.0) {
        // Before the first sample nothing depends on the clock. A transform sent once at this
        // clock before tf or robot_state_publisher listened (a slow start) is not sent again
        // until the clock moves: move it one step.
        clock_ns_ += step_ns_;
        last_nudge_ = std::chrono::steady_clock::now();
        publishClock();
      }
      if (secondsSince(last_clock_sent_) > 0.2) publishClock();  // for nodes that started late
      if (secondsSince(waiting_since_) > tf_timeout_) {
        char why[500];
        std::snprintf(why, sizeof why,
                      "dem_soil: no transform %s -> %s at t = %.3f s within %.1f s (tf_timeout): "
                      "is tractor_kinematics_node running on /use_sim_time with the implement's "
                      "robot_state_publisher?",
                      odom_frame_.c_str(), rotor_link_.c_str(), clockTime().toSec(), tf_timeout_);
        if (tracker_->follower().ready()) saveNodeCheckpoint("tf timeout", clock_ns_);
        fail(why);
      }
      return;
    }
    if (tracker_->follower().ready() && clock_ns_ > tracker_->startNs()) {
      // The DEM moves up to the sample just taken: the rotor runs between the last two.
      if (!stepDemTo(clock_ns_)) return;
      ++chunks_;
      if (pass_->phase() != dem::SoilPass::Phase::kPass) {
        phase_ = Phase::kLanding;
        ROS_INFO("dem_soil: pass done at pass time %.3f s; landing %.2f s", pass_->passTime(),
                 run_->config().land_s);
      }
      if (chunks_ % publish_every_ == 0) publishLive(clockTime());
      if (stop_after_ > 0 && run_->sim().time() - run_->passStart() >= stop_after_) {
        saveNodeCheckpoint("stop_after", clock_ns_ + step_ns_);
        phase_ = Phase::kDone;
        ros::shutdown();
        return;
      }
    }
  } else if (phase_ == Phase::kLanding) {
    if (!stepDemTo(clock_ns_ + step_ns_)) return;
    if (pass_->phase() == dem::SoilPass::Phase::kDone) {
      finishPass();
      phase_ = Phase::kLinger;
      if (seed_row_ > 0) {
        startSeeding();
        phase_ = Phase::kSeeding;
      }
    }
  } else if (phase_ == Phase::kSeeding) {
    if (seedingTick(clock_ns_ + step_ns_)) {
      finishSeeding();
      linger_until_ = t_next + linger_;
      phase_ = Phase::kLinger;
    }
  } else if (phase_ == Phase::kLinger) {
    // The clock runs on so that the monitors downstream publish on the final figures.
    if (flushProfiles() && t_next >= linger_until_) {
      phase_ = Phase::kDone;
      ROS_INFO("dem_soil: finished; report in %s", dir_.c_str());
      ros::shutdown();
      return;
    }
  } else {
    return;
  }
  if (checkpoint_every_ > 0 && (phase_ == Phase::kPass || phase_ == Phase::kLanding) &&
      tracker_->follower().ready() && run_->sim().time() >= next_ckpt_) {
    saveNodeCheckpoint("periodic", clock_ns_ + step_ns_);
    next_ckpt_ += checkpoint_every_;
  }
  diag_.update();
  clock_ns_ += step_ns_;
  publishClock();
  waiting_since_ = std::chrono::steady_clock::now();
}

bool DemSoilNode::flushProfiles() {
  // The final profile lines go out a few per tick (subscriber queues are short).
  for (int k = 0; k < 4 && !pending_profiles_.empty(); ++k) {
    pending_profiles_.front().header.stamp = clockTime();
    profile_pub_.publish(pending_profiles_.front());
    pending_profiles_.erase(pending_profiles_.begin());
  }
  return pending_profiles_.empty();
}

void DemSoilNode::finishPass() {
  dem::SoilBinResults res;
  nlohmann::json& j = summary_;
  j = pass_->finish(&res);
  const ros::Time stamp((clock_ns_ + step_ns_) * 1e-9);
  cloud_pub_.publish(toSurfaceCloud(res.surface, stamp, bin_frame_));
  heightmap_pub_.publish(toHeightmapMsg(res.surface, stamp, bin_frame_));
  for (size_t k = 0; k < res.profiles.size(); ++k) {
    pending_profiles_.push_back(
        toProfileCloud(res.profile_x[k], res.profile_y[k], res.profiles[k], stamp, bin_frame_));
  }
  straw_pub_.publish(toStrawCounts(run_->strawBefore(), res.straw_after, stamp, bin_frame_));
  const double breakage =
      res.clod_d.empty() ? 0.0 : quality::soilBreakageRate(res.clod_d, res.clod_m);
  clods_pub_.publish(toClodSizes(res.clod_d, res.clod_m, breakage, stamp, bin_frame_));
  j["source"] = "dem_soil_node";
  j["wall_s"] = secondsSince(wall0_);
  j["clock_step_s"] = step_ns_ * 1e-9;
  j["profiles_published"] = res.profiles.size();
  std::ofstream(dir_ + "/summary.json") << j.dump(2) << "\n";
  ROS_INFO("dem_soil: straw cleaning %s %%, flatness %.2f mm over %d lines, %.0f W",
           res.cleaning_percent ? std::to_string(*res.cleaning_percent).c_str() : "(no straw)",
           res.flatness_mm, res.flatness_lines, j["mean_power_w"].get<double>());
  linger_until_ = (clock_ns_ + step_ns_) * 1e-9 + linger_;
}

void DemSoilNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  using diagnostic_msgs::DiagnosticStatus;
  const char* names[] = {"pass", "landing", "seeding", "linger", "done"};
  const double waited = secondsSince(waiting_since_);
  if (waited > 1.0) {
    stat.summaryf(DiagnosticStatus::WARN, "waiting %.1f s for %s in tf", waited,
                  rotor_link_.c_str());
  } else {
    stat.summaryf(DiagnosticStatus::OK, "%s", names[static_cast<int>(phase_)]);
  }
  const double wall = secondsSince(wall0_);
  stat.add("dem_time_s", run_->sim().time());
  stat.add("pass_time_s", run_->sim().time() - run_->passStart());
  stat.add("particles", run_->sim().particles().size());
  stat.add("clock_steps", chunks_);
  if (seed_row_ > 0) stat.add("seeds_in_bin", seeding_ ? seeding_->count() : 0);
  stat.add("simulated_per_wall_s", wall > 0 ? (run_->sim().time() - dem_resumed_at_) / wall : 0.0);
}

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
