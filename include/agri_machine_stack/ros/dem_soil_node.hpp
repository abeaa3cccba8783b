// dem_soil_node: the DEM soil bin behind the rest of the stack. The rotor's pose comes from
// tf (tractor_kinematics_node and the implement's robot_state_publisher, through the URDF),
// its blades from the implement URDF's collision geometry. The DEM is slower than real
// time, so the node owns /clock: it advances the clock one step, waits for the rotor's
// transform at that time, moves the DEM on by the step, and publishes the surface, profiles,
// straw, clods, the tool's wrench and power and particle markers. Checkpoints on a period
// and at shutdown; a restart with resume continues from the last one. With seed_row set, the
// planter's seed_drops of that row then fall into the bin (dem::SeedPlacement) after the
// pass: where they rest, on straw or not, and their spacing indices join the report.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agri_machine_stack/SeedDrop.h"
#include "agri_machine_stack/dem/pass_tracker.hpp"
#include "agri_machine_stack/dem/soil_bin_run.hpp"
#include "agri_machine_stack/dem/soil_pass.hpp"
#include "agri_machine_stack/dem/tool_pose_follower.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

class DemSoilNode {
 public:
  DemSoilNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Writes the shutdown checkpoint when the pass is not finished.
  ~DemSoilNode();

 private:
  enum class Phase { kPass, kLanding, kSeeding, kLinger, kDone };
  void onTick(const ros::WallTimerEvent& e);
  /// The rotor's pose at the current clock from tf into the pass (dem::PassTracker); false
  /// while it is not there.
  bool sampleRotor();
  /// The bin frame on tf, once the tracker has laid the bin.
  void publishBinFrame(const ros::Time& t);
  /// Moves the DEM to the clock's time: the pass (dem::SoilPass) with the tool's load
  /// published, or after it only the soil and seeds. False when the DEM failed (the node stops).
  bool stepDemTo(int64_t clock_ns);
  /// Stops the node with exit status 1 (ros::shutdown from the callback; see run_node.hpp).
  void fail(const std::string& why);
  void publishClock();
  void publishLive(const ros::Time& stamp);
  void finishPass();
  /// Final profile lines, a few per tick; true when none is left.
  bool flushProfiles();
  // Seeding (dem_soil_seeding.cpp).
  void readSeedingParams(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  void startSeeding();
  /// Drops the stored seeds whose landing time has come, moves the DEM to t_next; true when
  /// the seeding is over (the row has passed the bin and the seeds have settled).
  bool seedingTick(int64_t next_ns);
  void finishSeeding();
  // Checkpoints (dem_soil_checkpoint.cpp). next_tick_ns: the clock of the tick that would
  // come next (the current one when it has not run yet).
  void saveNodeCheckpoint(const std::string& why, int64_t next_tick_ns);
  /// The node's state from output_dir (before the bed is built: a bad file stops the node
  /// at once); false when there is no checkpoint to resume from.
  bool readNodeState();
  /// The engine's state from node.ckpt, once the bed is built.
  void restoreEngine();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  ros::Time clockTime() const;

  ros::NodeHandle nh_;
  std::unique_ptr<dem::SoilBinRun> run_;
  std::unique_ptr<dem::PassTracker>
      tracker_;                          ///< the pass's poses and clock, once the bed is built
  std::unique_ptr<dem::SoilPass> pass_;  ///< the pass loop, the same as `agri dem run`'s
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Publisher clock_pub_, cloud_pub_, heightmap_pub_, profile_pub_, straw_pub_, wrench_pub_,
      power_pub_, clods_pub_, marker_pub_;
  ros::WallTimer timer_;
  diagnostic_updater::Updater diag_;

  // Parameters.
  std::string rotor_link_, odom_frame_, implement_frame_, bin_frame_, dir_;
  int64_t step_ns_ = 20000000, clock_ns_ = 1000000000;
  double tf_timeout_ = 30.0, start_timeout_ = 30.0, checkpoint_every_ = 0.05, stop_after_ = 0.0,
         linger_ = 2.0;
  long publish_every_ = 1;
  size_t marker_every_ = 1;
  bool resume_ = false;

  // State.
  Phase phase_ = Phase::kPass;
  double dem_t0_ = 0.0;  ///< DEM time at pass clock 0
  double linger_until_ = 0.0, next_ckpt_ = 0.0;
  bool failed_ = false;
  std::chrono::steady_clock::time_point waiting_since_, wall0_;
  std::chrono::steady_clock::time_point last_clock_sent_, last_nudge_;
  long chunks_ = 0;
  std::vector<sensor_msgs::PointCloud2> pending_profiles_;  ///< final lines, a few per tick
  nlohmann::json resume_pass_;                              ///< the pass's state at the checkpoint
  int64_t resume_next_tick_ns_ = 0;             ///< pass clock of the tick after the checkpoint
  std::vector<dem::RawSample> resume_samples_;  ///< the checkpoint's last two rotor samples
  double dem_resumed_at_ = 0.0;                 ///< DEM time (s) this run started from
  std::chrono::steady_clock::time_point first_transform_wall_;  ///< the rotor first seen in tf
  nlohmann::json summary_;  ///< the report (summary.json), the seeding added when it ends

  // Seeding: parameters, the drops stored by the callback, the seeds in the bin.
  int seed_row_ = 0;
  std::string seed_crop_;
  double seed_xr_ = 0.0, seeding_timeout_ = 5.0, seed_rest_speed_ = 0.01;
  ros::Subscriber seed_sub_;
  ros::Publisher seeds_pub_;
  std::vector<SeedDrop> drops_;
  std::optional<dem::SeedPlacement> seeding_;
  size_t drops_outside_ = 0, drops_seen_ = 0;
  bool row_past_bin_ = false;
  double seeding_start_ = 0.0, last_drop_t_ = 0.0, seeding_dt_ = 0.0;
};

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
