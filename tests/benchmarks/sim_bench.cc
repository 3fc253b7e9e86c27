// The whole simulated bench stepped at the 1 kHz servo rate: four arms
// holding the ball (contacts on every finger, pads live), reported as
// `real_time_factor` = simulated seconds per wall-clock second, in both arm
// dynamics modes, with the arm links colliding (the default) and without
// (only the tip balls and the object, as before link collisions). Numbers are
// recorded in docs/sim.md and docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include "tactus/core/units.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/sim/sim_bench.h"
#include "tactus/sim/sim_model.h"

namespace {

using tactus::JointVector;
using tactus::Pose;
using tactus::Vector3;
namespace sim = tactus::sim;

sim::SimModel LoadModel(sim::ArmDynamics dynamics, bool link_collisions) {
  sim::SimModel m = sim::LoadSimModel(std::string(TACTUS_SOURCE_DIR) + "/config/testbed.yaml");
  m.dynamics = dynamics;
  m.link_collisions = link_collisions;
  return m;
}

// Arms at the ball's acquisition pose (seed C.8) pushed 4 mm past touching,
// so that every finger squeezes the ball.
std::array<JointVector, sim::kNumArms> GraspJoints(const sim::SimModel& m) {
  Pose X = m.bench.Acquisition("ball").X_Sf;
  X.translation().x() += tactus::units::InchesToMetres(0.75) + 0.004;
  const auto solutions = tactus::kinematics::SolveIk(m.bench.model, X, m.bench.ik);
  JointVector q;
  tactus::kinematics::NearestSolution(m.bench.model, solutions, JointVector::Zero(), {}, &q);
  std::array<JointVector, sim::kNumArms> out;
  out.fill(q);
  return out;
}

void BM_SimBenchStep(benchmark::State& state) {
  const auto dynamics = state.range(0) == 0 ? sim::ArmDynamics::kReduced : sim::ArmDynamics::kFull;
  const bool links = state.range(1) != 0;
  const sim::SimModel model = LoadModel(dynamics, links);
  sim::SimBench bench(model, 1);
  // Start touching, then command the squeeze and let it settle.
  auto q = GraspJoints(model);
  Pose X = model.bench.Acquisition("ball").X_Sf;
  X.translation().x() += tactus::units::InchesToMetres(0.75) - 0.001;
  JointVector q_touch;
  tactus::kinematics::NearestSolution(
      model.bench.model, tactus::kinematics::SolveIk(model.bench.model, X), q[0], {}, &q_touch);
  std::array<JointVector, sim::kNumArms> start;
  start.fill(q_touch);
  bench.ResetArms(start);
  for (int a = 0; a < sim::kNumArms; ++a) {
    const auto counts = model.bench.drive[static_cast<std::size_t>(a)].CountsFromJoints(
        q[static_cast<std::size_t>(a)]);
    for (int j = 0; j < sim::kJointsPerArm; ++j) bench.motor(a, j).SetCommand(counts[j]);
  }
  bench.StepSamples(500);
  int touching = 0;
  for (const auto& f : bench.truth().fingers) touching += f.touching_object ? 1 : 0;

  std::int64_t samples = 0;
  for (auto _ : state) {
    bench.StepSample();
    ++samples;
  }
  benchmark::DoNotOptimize(bench.truth().X_PO.translation().z());
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(samples) * model.sample_time_s, benchmark::Counter::kIsRate);
  state.counters["fingers_touching"] = touching;
  state.counters["ode_messages"] = bench.ode_message_count();
  state.counters["link_contacts"] = bench.truth().link_contact_count;
  state.SetLabel(std::string(dynamics == sim::ArmDynamics::kReduced ? "reduced" : "full") +
                 (links ? ", link collisions" : ", tips only"));
}
BENCHMARK(BM_SimBenchStep)
    ->ArgsProduct({{0, 1}, {1, 0}})
    ->ArgNames({"full", "links"})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
