#include "agri_machine_stack/dem/soil_pass.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "agri_machine_stack/dem/checkpoint.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {

namespace fs = std::filesystem;

constexpr const char* kToolCsv = "/tool.csv";
constexpr const char* kPartsCsv = "/tool_parts.csv";

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 vecFrom(const nlohmann::json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

const char* phaseName(SoilPass::Phase p) {
  return p == SoilPass::Phase::kPass ? "pass" : p == SoilPass::Phase::kLanding ? "landing" : "done";
}

std::string sidecarOf(const std::string& ckpt) {
  const std::string ext = ".ckpt";
  const bool has =
      ckpt.size() > ext.size() && ckpt.compare(ckpt.size() - ext.size(), ext.size(), ext) == 0;
  return (has ? ckpt.substr(0, ckpt.size() - ext.size()) : ckpt) + ".pass.json";
}

}  // namespace

SoilPass::SoilPass(SoilBinRun& run, PoseSource pose, Options options)
    : run_(run), pose_(std::move(pose)), o_(std::move(options)) {
  if (!pose_) throw DemError("SoilPass: no pose source for the rotor");
  const double dt = run_.sim().dt();
  sample_every_ = std::max(1L, std::lround(o_.sample_s / dt));
  t0_ = run_.passStart();
  next_ckpt_ = run_.sim().time() + o_.checkpoint_every_s;
  wall0_ = std::chrono::steady_clock::now();
}

void SoilPass::openCsv(bool append) {
  const auto mode = append ? std::ios::app : std::ios::trunc;
  tool_.open(o_.dir + kToolCsv, std::ios::out | mode);
  parts_.open(o_.dir + kPartsCsv, std::ios::out | mode);
  if (!tool_ || !parts_) throw DemError(o_.dir + kToolCsv + ": cannot write");
  tool_ << std::setprecision(17);
  parts_ << std::setprecision(17);
}

void SoilPass::begin() {
  openCsv(false);
  tool_ << "t_s,force_x_n,force_y_n,force_z_n,axis_torque_nm,power_w\n";
  // The same per blade (the URDF's blade links): the soil's force and axis torque on each.
  parts_ << "t_s,part,link,force_x_n,force_y_n,force_z_n,axis_torque_nm\n";
  run_.sim().resetProfile();
  builds0_ = run_.sim().neighbors().builds();
}

nlohmann::json SoilPass::state() {
  tool_.flush();
  parts_.flush();
  const BinRotor& r = run_.rotor();
  nlohmann::json pose = nlohmann::json::array();
  for (int k = 0; k < 16; ++k) pose.push_back(r.mesh->pose().matrix()(k / 4, k % 4));
  // nlohmann writes doubles with 17 digits: they read back to the same bits.
  return {
      {"dem_time_s", run_.sim().time()},
      {"phase", phaseName(phase_)},
      {"land_until_s", land_until_},
      {"next_checkpoint_s", next_ckpt_},
      {"pass_steps", pass_steps_},
      {"steps", steps_},
      {"frame", frame_},
      {"speed_samples", speed_n_},
      {"sums",
       {{"axis_torque_nm", torque_sum_},
        {"power_w", power_sum_},
        {"active_fraction", active_sum_},
        {"speed_mps", speed_sum_},
        {"omega_radps", omega_sum_},
        {"force_n", vec(force_sum_)},
        {"moment_nm", vec(moment_sum_)}}},
      {"rotor",
       {{"pose", pose}, {"linear", vec(r.mesh->linear())}, {"angular", vec(r.mesh->angular())}}},
      {"tool_csv_bytes", fs::file_size(o_.dir + kToolCsv)},
      {"tool_parts_csv_bytes", fs::file_size(o_.dir + kPartsCsv)}};
}

std::string SoilPass::save(const std::string& name) {
  const std::string ckpt = o_.dir + "/" + name + ".ckpt";
  saveCheckpoint(run_.sim(), ckpt);
  const std::string side = sidecarOf(ckpt), tmp = side + ".tmp";
  {
    std::ofstream f(tmp);
    f << state().dump(2) << "\n";
    if (!f) throw DemError(tmp + ": cannot write the pass state");
  }
  fs::rename(tmp, side);
  last_ckpt_t_ = run_.sim().time();
  last_ckpt_path_ = ckpt;
  return ckpt;
}

nlohmann::json SoilPass::readState(const std::string& ckpt) {
  const std::string side = sidecarOf(ckpt);
  std::ifstream f(side);
  if (!f) {
    throw DemError(side + ": missing; the checkpoint " + ckpt +
                   " needs the pass state written beside it (sums, frames, CSV lengths)");
  }
  nlohmann::json j;
  try {
    f >> j;
  } catch (const nlohmann::json::exception& e) {
    throw DemError(side + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("dem_time_s"))
    throw DemError(side + ": not a soil pass state (no dem_time_s)");
  return j;
}

void SoilPass::resume(const std::string& ckpt, const nlohmann::json& state) {
  loadCheckpoint(run_.sim(), ckpt);
  restore(state, sidecarOf(ckpt), ckpt);
}

void SoilPass::restore(const nlohmann::json& j, const std::string& file,
                       const std::string& checkpoint) {
  try {
    const double t = j.at("dem_time_s").get<double>();
    if (t != run_.sim().time()) {
      std::ostringstream s;
      s << std::setprecision(17) << file << ": dem_time_s " << t << " is not the checkpoint's time "
        << run_.sim().time() << " (the state of another checkpoint)";
      throw DemError(s.str());
    }
    const std::string ph = j.at("phase").get<std::string>();
    if (ph == "pass") {
      phase_ = Phase::kPass;
    } else if (ph == "landing") {
      phase_ = Phase::kLanding;
    } else if (ph == "done") {
      phase_ = Phase::kDone;
    } else {
      throw DemError(file + ": phase \"" + ph + "\" is not pass, landing or done");
    }
    land_until_ = j.at("land_until_s").get<double>();
    next_ckpt_ = j.at("next_checkpoint_s").get<double>();
    pass_steps_ = j.at("pass_steps").get<long>();
    steps_ = j.at("steps").get<long>();
    frame_ = j.at("frame").get<long>();
    speed_n_ = j.at("speed_samples").get<long>();
    if (pass_steps_ < 0 || steps_ < pass_steps_ || frame_ < 0 || speed_n_ < 0 ||
        speed_n_ > pass_steps_)
      throw DemError(file + ": the step, frame and sample counts contradict each other");
    const auto& s = j.at("sums");
    torque_sum_ = s.at("axis_torque_nm").get<double>();
    power_sum_ = s.at("power_w").get<double>();
    active_sum_ = s.at("active_fraction").get<double>();
    speed_sum_ = s.at("speed_mps").get<double>();
    omega_sum_ = s.at("omega_radps").get<double>();
    force_sum_ = vecFrom(s.at("force_n"));
    moment_sum_ = vecFrom(s.at("moment_nm"));
    Eigen::Matrix4d m;
    for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = j.at("rotor").at("pose").at(k).get<double>();
    run_.rotor().setPose(Eigen::Isometry3d(m), vecFrom(j.at("rotor").at("linear")),
                         vecFrom(j.at("rotor").at("angular")));
    // The rows written after the checkpoint are cut off: the resumed pass writes them again.
    for (const auto& [key, name] :
         {std::pair{"tool_csv_bytes", kToolCsv}, {"tool_parts_csv_bytes", kPartsCsv}}) {
      const auto bytes = j.at(key).get<uintmax_t>();
      const std::string path = o_.dir + name;
      std::error_code ec;
      const uintmax_t have = fs::file_size(path, ec);
      if (ec || have < bytes) {
        throw DemError(path + ": " + (ec ? "missing" : std::to_string(have) + " bytes") + ", but " +
                       file + " says it held " + std::to_string(bytes) +
                       " at the checkpoint (resume into the run's own output.dir)");
      }
      fs::resize_file(path, bytes);
    }
  } catch (const nlohmann::json::exception& e) {
    throw DemError(file + ": not a soil pass state (" + e.what() + ")");
  }
  openCsv(true);
  last_ckpt_t_ = run_.sim().time();
  last_ckpt_path_ = checkpoint;
  resumed_from_ = checkpoint + " (t = " + std::to_string(run_.sim().time()) + " s)";
  run_.sim().resetProfile();
  builds0_ = run_.sim().neighbors().builds();
}

double SoilPass::passTime() const { return run_.sim().time() - t0_; }

void SoilPass::sampleRow() {
  const ToolMesh& m = *run_.rotor().mesh;
  const double t = passTime();
  tool_ << t << "," << m.force.x() << "," << m.force.y() << "," << m.force.z() << ","
        << m.axisTorque() << "," << m.power() << "\n";
  for (size_t k = 0; k < m.partCount(); ++k) {
    const Vec3& g = m.part_force[k];
    parts_ << t << "," << k << "," << m.partName(k) << "," << g.x() << "," << g.y() << "," << g.z()
           << "," << m.partAxisTorque(k) << "\n";
  }
}

void SoilPass::stepOnce() {
  Simulation& sim = run_.sim();
  const BinRotor& rotor = run_.rotor();
  const SoilBinConfig& cfg = run_.config();
  if (phase_ == Phase::kPass) {
    pose_(sim.time() + sim.dt() - t0_);
    if (rotor.mesh->pose().translation().x() >= rotor.x0 + cfg.distance) {
      rotor.lift();  // out of the soil: what was thrown lands before anything is measured
      phase_ = Phase::kLanding;
      land_until_ = sim.time() + cfg.land_s;
    }
  }
  try {
    sim.step();
  } catch (const DemError& e) {
    // A blow-up: the last checkpoint before it is kept (never overwritten with a bad state).
    throw DemError(std::string(e.what()) +
                   (last_ckpt_t_ >= 0 && !last_ckpt_path_.empty()
                        ? "; the last good checkpoint is " + last_ckpt_path_ +
                              " (t = " + std::to_string(last_ckpt_t_) + " s)"
                        : ""));
  }
  ++steps_;
  ++steps_this_run_;
  if (phase_ == Phase::kPass) {
    const ToolMesh& m = *rotor.mesh;
    ++pass_steps_;
    force_sum_ += m.force;
    moment_sum_ += m.torque;
    torque_sum_ += m.axisTorque();
    power_sum_ += m.power();
    active_sum_ += static_cast<double>(sim.activeCount()) / sim.particles().size();
    omega_sum_ += m.angular().norm();
    if (m.pose().translation().x() >= 0.0) {  // the speed over the bin, not the run-up
      speed_sum_ += m.linear().x();
      ++speed_n_;
    }
    if (pass_steps_ % sample_every_ == 0) sampleRow();
    const double travelled = m.pose().translation().x() - rotor.x0;
    if (o_.vtk_frames > 0 && frame_ < o_.vtk_frames &&
        travelled >= cfg.distance * static_cast<double>(frame_) / o_.vtk_frames) {
      writeVtk(sim, o_.dir + "/frame_" + std::to_string(frame_++) + ".vtk");
    }
  } else if (phase_ == Phase::kLanding && sim.time() + 0.5 * sim.dt() >= land_until_) {
    phase_ = Phase::kDone;
  }
  if (o_.checkpoint_every_s > 0 && phase_ != Phase::kDone && sim.time() >= next_ckpt_) {
    next_ckpt_ += o_.checkpoint_every_s;
    save(o_.checkpoint);
  }
  maybeProgress();
}

void SoilPass::maybeProgress() {
  if (!o_.progress) return;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  if (wall - last_progress_ < o_.progress_s) return;
  last_progress_ = wall;
  const BinRotor& r = run_.rotor();
  const SoilBinConfig& cfg = run_.config();
  const double rate = steps_this_run_ / std::max(1e-9, wall);
  // Simulated time left: the distance still to work at the rotor's speed, then the landing.
  double left = phase_ == Phase::kLanding ? land_until_ - run_.sim().time() : 0.0;
  if (phase_ == Phase::kPass) {
    const double v = std::max(1e-6, std::abs(r.mesh->linear().x()));
    left = (r.x0 + cfg.distance - r.mesh->pose().translation().x()) / v + cfg.land_s;
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "t = " << passTime() << " s (" << phaseName(phase_)
    << "), " << std::setprecision(0) << rate << " steps/s, " << rate * run_.sim().particles().size()
    << " particle-steps/s, ETA " << std::max(0.0, left) / run_.sim().dt() / std::max(1e-9, rate)
    << " s";
  o_.progress(s.str());
}

ToolLoad SoilPass::advanceTo(double t_dem, const std::atomic<bool>* stop) {
  Simulation& sim = run_.sim();
  const long steps0 = pass_steps_;
  const Vec3 f0 = force_sum_, m0 = moment_sum_;
  const double tq0 = torque_sum_, p0 = power_sum_;
  while (phase_ != Phase::kDone && sim.time() + 0.5 * sim.dt() < t_dem) {
    if (stop && stop->load()) break;
    stepOnce();
  }
  ToolLoad l;
  l.steps = pass_steps_ - steps0;
  if (l.steps > 0) {
    const double n = static_cast<double>(l.steps);
    l.force = (force_sum_ - f0) / n;
    l.moment = (moment_sum_ - m0) / n;
    l.axis_torque = (torque_sum_ - tq0) / n;
    l.power = (power_sum_ - p0) / n;
  }
  return l;
}

bool SoilPass::runToEnd(const std::atomic<bool>* stop) {
  advanceTo(1e300, stop);
  return phase_ == Phase::kDone;
}

ToolLoad SoilPass::meanLoad() const {
  ToolLoad l;
  l.steps = pass_steps_;
  if (pass_steps_ == 0) return l;
  const double n = static_cast<double>(pass_steps_);
  l.force = force_sum_ / n;
  l.moment = moment_sum_ / n;
  l.axis_torque = torque_sum_ / n;
  l.power = power_sum_ / n;
  return l;
}

nlohmann::json SoilPass::finish(SoilBinResults* results) {
  tool_.flush();
  parts_.flush();
  const SoilBinResults res = run_.measure();
  if (res.soil_moving_percent > 10.0) {
    std::cerr << "[dem] warning: run.land_s: " << res.soil_moving_percent
              << " % of the bed's soil still moves faster than output.surface_max_speed when it is "
                 "measured; the surface (heightmaps, flatness, the strip's level) leaves it out: "
                 "land for longer\n";
  }
  run_.writeAfter(res, o_.dir);
  writeVtk(run_.sim(), o_.dir + "/frame_final.vtk");
  saveCheckpoint(run_.sim(), o_.dir + "/final.ckpt");
  nlohmann::json j = run_.summary(res);
  const ToolLoad l = meanLoad();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  j["pass_particle_steps_per_s"] =
      steps_this_run_ * static_cast<double>(run_.sim().particles().size()) / std::max(1e-9, wall);
  j["mean_axis_torque_nm"] = l.axis_torque;
  j["mean_power_w"] = l.power;
  j["mean_force_n"] = vec(l.force);  // the soil's force on the rotor, bin frame
  j["mean_active_fraction"] = pass_steps_ ? active_sum_ / pass_steps_ : 1.0;
  j["forward_speed_mps"] =
      speed_n_ ? nlohmann::json(speed_sum_ / speed_n_) : nlohmann::json(nullptr);
  j["rotor_rpm"] = pass_steps_ ? nlohmann::json(omega_sum_ / pass_steps_ * 30.0 / M_PI)
                               : nlohmann::json(nullptr);
  j["pass_steps"] = pass_steps_;
  j["step_profile"] = nullptr;
  if (run_.sim().options().profile) {
    // Where this run's steps went (output.profile): the shares of the engine's own clock, from
    // begin() or the resume on.
    const StepProfile& pr = run_.sim().profile();
    const double all = std::max(1e-300, pr.total());
    j["step_profile"] = {{"integration", pr.integration / all},
                         {"neighbours", pr.neighbours / all},
                         {"pairs", pr.pairs / all},
                         {"bonds", pr.bonds / all},
                         {"walls", pr.walls / all},
                         {"tools", pr.tools / all},
                         {"timed_s", pr.total()},
                         {"steps", pr.steps},
                         {"neighbour_builds", run_.sim().neighbors().builds() - builds0_}};
  }
  j["vtk_frames_written"] = frame_;
  j["resumed_from"] =
      resumed_from_.empty() ? nlohmann::json(nullptr) : nlohmann::json(resumed_from_);
  if (results) *results = res;
  return j;
}

}  // namespace dem
}  // namespace agri_machine_stack
