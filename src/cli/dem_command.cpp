// `agri dem run SCENARIO.yaml`: a soil bin from the command line: generate and settle the
// bed, lay straw, drive a rotor through it, write the measurements, VTK frames and a
// summary, with a progress line. SIGINT or SIGTERM writes a checkpoint and exits with 130;
// --resume continues from it (or from a periodic checkpoint) to the very same results.
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "agri_machine_stack/cli/commands.hpp"
#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/dem/soil_bin_run.hpp"
#include "agri_machine_stack/dem/soil_pass.hpp"

namespace agri_machine_stack {
namespace cli {
namespace {

std::atomic<bool> g_interrupted{false};
void onSignal(int) { g_interrupted = true; }

/// SIGINT and SIGTERM set g_interrupted while it lives; the handlers before it come back after.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted = false;
    int_ = std::signal(SIGINT, onSignal);
    term_ = std::signal(SIGTERM, onSignal);
  }
  ~InterruptGuard() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*int_)(int) = SIG_DFL;
  void (*term_)(int) = SIG_DFL;
};

struct RunOptions {
  std::string scenario, resume;
};

nlohmann::json runDem(const RunOptions& o, bool print) {
  const dem::SoilBinConfig cfg = dem::loadSoilBinConfig(o.scenario);
  const auto wall0 = std::chrono::steady_clock::now();
  // A resume's pass state is read first: a missing one stops the run before the bed is built.
  const nlohmann::json resume_state =
      o.resume.empty() ? nlohmann::json() : dem::SoilPass::readState(o.resume);
  dem::SoilBinRun run(cfg);
  const std::string& dir = cfg.dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw dem::DemError(o.scenario + ": output.dir " + dir + ": cannot create (" + ec.message() +
                        ")");
  run.prepare();
  run.writeBefore(dir);
  // The scenario drives the rotor: its speed and rotor speed from the tool section.
  const dem::BinRotor& rotor = run.rotor();
  dem::SoilPass::Options po;
  po.dir = dir;
  po.checkpoint_every_s = cfg.checkpoint_every_s;
  po.vtk_frames = cfg.vtk_frames;
  po.progress_s = cfg.progress_s;
  po.progress = [](const std::string& line) { std::cerr << "[dem] " << line << "\n"; };
  dem::SoilPass pass(
      run, [&rotor](double t) { rotor.place(t); }, po);
  if (o.resume.empty()) {
    pass.begin();
  } else {
    pass.resume(o.resume, resume_state);
    std::cerr << "[dem] resumed from " << pass.resumedFrom() << "\n";
  }
  {
    InterruptGuard guard;
    if (!pass.runToEnd(&g_interrupted)) {
      const std::string ckpt = pass.save("interrupted");
      throw ExitStatus(130, "interrupted at pass time " + std::to_string(pass.passTime()) +
                                " s: checkpoint " + ckpt + " (continue with --resume " + ckpt +
                                ")");
    }
  }
  nlohmann::json j = pass.finish();
  j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::ofstream(dir + "/summary.json") << j.dump(2) << "\n";
  if (print) std::cout << j.dump(2) << "\n";
  return j;
}

}  // namespace

void addDemCommand(CLI::App& app) {
  CLI::App* d = app.add_subcommand("dem", "DEM soil-straw-tool simulation");
  d->require_subcommand(1);
  auto o = std::make_shared<RunOptions>();
  CLI::App* r = d->add_subcommand("run", "run a soil-bin scenario (config/dem/*.yaml)");
  r->add_option("scenario", o->scenario, "scenario YAML")->required()->check(CLI::ExistingFile);
  r->add_option("--resume", o->resume, "continue from a checkpoint written by an interrupted run")
      ->check(CLI::ExistingFile);
  r->callback([o]() { runDem(*o, true); });
  addCalibrateCommand(*d);
}

void prepareDemScenario(const std::string& scenario) {
  const dem::SoilBinConfig cfg = dem::loadSoilBinConfig(scenario);
  dem::SoilBinRun run(cfg);
  run.prepare();
  std::cerr << "[dem] bed of " << scenario << " ready: " << run.sim().particles().size()
            << " particles\n";
}

nlohmann::json runDemScenario(const std::string& scenario) {
  RunOptions o;
  o.scenario = scenario;
  return runDem(o, false);
}

}  // namespace cli
}  // namespace agri_machine_stack
