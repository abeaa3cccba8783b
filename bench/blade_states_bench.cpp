// Cost of one blade-state update per machine (the blade_state_node's work per message) and
// of one tractor-implement RK4 step. Prints Google Benchmark figures; run bench/run.
#include <benchmark/benchmark.h>

#include "agri_machine_stack/blades/blade_kinematics.hpp"
#include "agri_machine_stack/kinematics/tractor_implement_model.hpp"

using namespace agri_machine_stack;

static void BladeStates(benchmark::State& state, const char* file) {
  const auto impl = machine::loadImplementFile(std::string(AMS_SOURCE_DIR) + "/urdf/" + file);
  std::map<std::string, blades::JointMotion> joints;
  for (const auto& r : impl.rotors) joints[r.joint] = blades::JointMotion{0.3, 25.0};
  blades::ImplementState st;
  st.linear = Eigen::Vector3d(1.2, 0.0, 0.0);
  st.angular = Eigen::Vector3d(0.0, 0.0, 0.1);
  size_t n = 0;
  for (auto _ : state) {
    st.odom_to_implement.translation().x() += 1e-3;
    const auto s = computeBladeStates(impl, st, joints);
    n = s.blades.size();
    benchmark::DoNotOptimize(s);
  }
  state.counters["blades"] = static_cast<double>(n);
  state.counters["blades_per_s"] =
      benchmark::Counter(static_cast<double>(n * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BladeStates, vrt, "vrt.urdf");
BENCHMARK_CAPTURE(BladeStates, plow, "plow.urdf");
BENCHMARK_CAPTURE(BladeStates, cult, "cult.urdf");
BENCHMARK_CAPTURE(BladeStates, plant, "plant.urdf");

static void TrailedStep(benchmark::State& state) {
  kinematics::HitchGeometry h;
  h.mount = kinematics::Mount::kTrailed;
  h.base_to_hitch.translation() = Eigen::Vector3d(-0.6, 0, 0.45);
  h.implement_to_hitch.translation() = Eigen::Vector3d(3.0, 0, 0.45);
  kinematics::TractorImplementModel m(2.4, h, 0.01);
  m.reset(0.0, {});
  double t = 0.0;
  for (auto _ : state) {
    t += 0.02;  // one 50 Hz tick = 2 RK4 substeps
    m.stepBicycle(t, 2.0, 0.2);
    benchmark::DoNotOptimize(m.articulation());
  }
}
BENCHMARK(TrailedStep);

BENCHMARK_MAIN();
