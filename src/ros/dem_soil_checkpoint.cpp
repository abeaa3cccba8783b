// dem_soil_node's checkpoints: the engine's state (node.ckpt) and the node's own
// (node_state.json: the pass's state from dem::SoilPass, where the pass clock stood and the
// rotor's last two raw tf samples), so that a resumed pass takes the very steps the uninterrupted
// one takes.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/ros/dem_soil_node.hpp"
#include "agri_machine_stack/ros/param_reader.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {
namespace {

nlohmann::json poseJson(const Eigen::Isometry3d& p) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) j.push_back(p.matrix()(r, c));
  }
  return j;
}

Eigen::Isometry3d poseFrom(const nlohmann::json& j) {
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = j.at(k).get<double>();
  return Eigen::Isometry3d(m);
}

}  // namespace

void DemSoilNode::saveNodeCheckpoint(const std::string& why, int64_t next_tick_ns) {
  dem::saveCheckpoint(run_->sim(), dir_ + "/node.ckpt");
  nlohmann::json j;
  j["why"] = why;
  j["pass"] = pass_->state();  // sums, frames, CSV lengths, the rotor's pose and phase
  j["next_tick_ns"] = next_tick_ns - tracker_->startNs();  // on the pass clock (0: the bin laid)
  j["raw_samples"] = nlohmann::json::array();
  for (const auto& s : tracker_->rawSamples()) {
    j["raw_samples"].push_back({{"pass_clock_ns", s.first}, {"pose", poseJson(s.second)}});
  }
  // Written beside and renamed into place: a node stopped while writing keeps the last one.
  const std::string state = dir_ + "/node_state.json";
  std::ofstream(state + ".tmp") << j.dump(2) << "\n";
  std::filesystem::rename(state + ".tmp", state);
  ROS_INFO("dem_soil: checkpoint (%s) at DEM t = %.4f s in %s/node.ckpt", why.c_str(),
           run_->sim().time(), dir_.c_str());
}

bool DemSoilNode::readNodeState() {
  const std::string ckpt = dir_ + "/node.ckpt", state = dir_ + "/node_state.json";
  std::ifstream f(state);
  if (!f || !std::ifstream(ckpt)) return false;
  nlohmann::json j;
  std::string phase;
  try {
    f >> j;
    resume_pass_ = j.at("pass");
    phase = resume_pass_.at("phase").get<std::string>();
    resume_next_tick_ns_ = j.at("next_tick_ns").get<int64_t>();
    for (const auto& s : j.at("raw_samples")) {
      resume_samples_.emplace_back(s.at("pass_clock_ns").get<int64_t>(), poseFrom(s.at("pose")));
    }
  } catch (const nlohmann::json::exception& e) {
    throw ParamError(state + ": not a dem_soil_node checkpoint state (" + e.what() + ")");
  }
  if (phase == "landing") {
    phase_ = Phase::kLanding;
  } else if (phase != "pass") {
    throw ParamError(state + ": pass.phase \"" + phase +
                     "\": a checkpoint is written during the pass or the landing only");
  }
  if (phase_ == Phase::kPass && resume_samples_.size() != 2) {
    throw ParamError(state + ": raw_samples holds " + std::to_string(resume_samples_.size()) +
                     " rotor samples; a pass checkpoint needs the last two");
  }
  return true;
}

void DemSoilNode::restoreEngine() {
  const std::string ckpt = dir_ + "/node.ckpt";
  dem::loadCheckpoint(run_->sim(), ckpt);
  try {
    pass_->restore(resume_pass_, dir_ + "/node_state.json", ckpt);
  } catch (const dem::DemError& e) {
    throw ParamError(e.what());
  }
  dem_resumed_at_ = run_->sim().time();
  if (phase_ == Phase::kLanding) {
    // The rotor already stands lifted (its pose came with the pass state): landing goes on
    // from the clock's start, no tf needed; the first tick is the one that followed the
    // checkpoint.
    tracker_->resumeClock(clock_ns_, resume_next_tick_ns_);
  }
  ROS_INFO("dem_soil: resumed from %s", pass_->resumedFrom().c_str());
}

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
