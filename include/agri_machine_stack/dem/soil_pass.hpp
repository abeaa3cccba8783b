// The pass loop of a soil bin, ROS-free: the one both `agri dem run` and dem_soil_node run.
// It steps the DEM with the rotor where a pose source puts it, sums the soil's load on the
// rotor, writes tool.csv, tool_parts.csv and the VTK frames, lifts the rotor clear once it
// has worked the scenario's distance, lets the thrown soil land, and gives the summary's tool
// figures. Its state (the sums, the frame and step counts, where the CSV files stood) is saved
// beside each checkpoint, so a pass resumed from one ends exactly as the uninterrupted pass.
//
// One step, in this order:
//   1. the pose source places the rotor for the step's end time (pass clock);
//   2. a rotor that has worked `run.distance` is lifted 1 m clear, and the landing starts;
//   3. the DEM steps;
//   4. during the pass: the load is summed, every `sample_s` a row goes to tool.csv and
//      tool_parts.csv, and a VTK frame is written at each 1/vtk_frames of the distance;
//   5. the landing ends `run.land_s` after the lift;
//   6. a periodic checkpoint, and the progress line.
#pragma once

#include <atomic>
#include <chrono>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "agri_machine_stack/dem/soil_bin_run.hpp"

namespace agri_machine_stack {
namespace dem {

/// The soil's load on the rotor, averaged over a run of steps.
struct ToolLoad {
  Vec3 force = Vec3::Zero();   ///< N, bin frame
  Vec3 moment = Vec3::Zero();  ///< N m about the rotor axis point, bin frame
  double axis_torque = 0.0;    ///< N m about the rotor axis
  double power = 0.0;          ///< W delivered to the soil
  long steps = 0;              ///< the steps averaged (0: none, the means are 0)
};

class SoilPass {
 public:
  enum class Phase { kPass, kLanding, kDone };

  struct Options {
    std::string dir;  ///< where the CSV files, frames and checkpoints go
    /// Periodic checkpoint name in dir (<name>.ckpt and <name>.pass.json) and its period in
    /// DEM seconds (0: none; a caller that saves its own state uses state()).
    std::string checkpoint = "checkpoint";
    double checkpoint_every_s = 0.05;
    int vtk_frames = 4;       ///< frames over the worked distance (0: none)
    double sample_s = 0.002;  ///< s between the rows of tool.csv (at least one step)
    double progress_s = 2.0;  ///< wall s between progress lines
    /// Receives the progress lines (none when empty).
    std::function<void(const std::string&)> progress;
  };

  /// Places the rotor for the pass clock t (s since the pass started).
  using PoseSource = std::function<void(double t)>;

  /// `run` must be prepared (SoilBinRun::prepare). Opens nothing yet.
  SoilPass(SoilBinRun& run, PoseSource pose, Options options);

  /// A new pass: tool.csv and tool_parts.csv truncated, with their headers.
  void begin();
  /// The pass state saved beside checkpoint `ckpt` (<name>.pass.json): read before any
  /// expensive work, so a missing or broken file stops the run at once. Throws DemError
  /// naming the file.
  static nlohmann::json readState(const std::string& ckpt);
  /// Continues the pass saved in `ckpt` (written by save): the engine from it, this class's
  /// state from `state` (readState), the CSV files cut back to where they stood then. Throws
  /// DemError naming the file and what is wrong (another pass's state, a CSV file shorter
  /// than it was).
  void resume(const std::string& ckpt, const nlohmann::json& state);
  /// The same from a state the caller stored itself (state()), after it restored the engine
  /// from `checkpoint`; `file` names the state in errors.
  void restore(const nlohmann::json& state, const std::string& file, const std::string& checkpoint);

  /// Steps until DEM time t_dem, the end of the landing, or *stop (checked every step).
  /// Returns the mean load over the pass steps taken.
  ToolLoad advanceTo(double t_dem, const std::atomic<bool>* stop = nullptr);
  /// Steps to the end of the landing (or *stop); true when the pass is done.
  bool runToEnd(const std::atomic<bool>* stop = nullptr);

  /// <dir>/<name>.ckpt and <dir>/<name>.pass.json; returns the checkpoint's path.
  std::string save(const std::string& name);
  /// Everything the pass needs to go on (the CSV files flushed first).
  nlohmann::json state();

  /// Measures the bin, writes the files after the pass (SoilBinRun::writeAfter,
  /// frame_final.vtk, final.ckpt) and returns the summary with the tool figures.
  nlohmann::json finish(SoilBinResults* results = nullptr);

  Phase phase() const { return phase_; }
  double passTime() const;
  /// The mean load over the whole pass so far.
  ToolLoad meanLoad() const;
  /// "<ckpt> (t = ... s)" when resumed, empty otherwise.
  const std::string& resumedFrom() const { return resumed_from_; }

 private:
  void openCsv(bool append);
  void stepOnce();
  void sampleRow();
  void maybeProgress();

  SoilBinRun& run_;
  PoseSource pose_;
  Options o_;
  std::ofstream tool_, parts_;
  Phase phase_ = Phase::kPass;
  double t0_ = 0.0, land_until_ = 0.0, next_ckpt_ = 0.0, last_ckpt_t_ = -1.0;
  long sample_every_ = 1, pass_steps_ = 0, steps_ = 0, steps_this_run_ = 0;
  long builds0_ = 0;  ///< neighbour builds before begin() or the resume (step_profile)
  long speed_n_ = 0, frame_ = 0;
  double torque_sum_ = 0.0, power_sum_ = 0.0, active_sum_ = 0.0, speed_sum_ = 0.0, omega_sum_ = 0.0;
  Vec3 force_sum_ = Vec3::Zero(), moment_sum_ = Vec3::Zero();
  std::string last_ckpt_path_, resumed_from_;
  std::chrono::steady_clock::time_point wall0_;
  double last_progress_ = 0.0;
};

}  // namespace dem
}  // namespace agri_machine_stack
