// A scenario's set-up: from the loaded scenario to a daemon config, a
// simulated bench with the scenario's overrides and errors, and the lockstep
// daemon on a memq:// node (docs/scenarios.md "Format").
#include <cmath>
#include <memory>
#include <utility>

#include "scenario_run.h"
#include "tactus/core/error.h"

namespace tactus::app {
namespace {

// The daemon config file, made lockstep on memq:// with the scenario's seed,
// object and grasp.
DaemonConfig ScenarioDaemonConfig(const Scenario& sc) {
  DaemonConfig cfg = LoadDaemonConfig(sc.daemon_config_file);
  if (cfg.backend != BackendKind::kSim)
    throw ConfigError(sc.file + ": daemon_config: '" + sc.daemon_config_file + "' has backend '" +
                      BackendName(cfg.backend) +
                      "'; scenarios need the simulated bench (backend: sim) for ground truth");
  cfg.mode = RunMode::kLockstep;
  cfg.lcm.url = "memq://";
  if (sc.seed) cfg.seed = *sc.seed;
  cfg.acquire.object = sc.object;
  if (!sc.grasp.empty()) cfg.acquire.grasp = sc.grasp;
  return cfg;
}

// The simulated bench as the scenario wants it; the controller keeps the file's calibration.
sim::SimModel ScenarioBenchModel(const Scenario& sc, const DaemonConfig& cfg) {
  sim::SimModel model = sim::LoadSimModel(cfg.bench_file);
  sim::SelectObject(model, AcquireObjectName(sc.object));
  if (sc.finger_type) sim::SelectFingerType(model, *sc.finger_type);
  if (sc.ode_stepper) model.ode.stepper = *sc.ode_stepper;
  if (sc.link_collisions) model.link_collisions = *sc.link_collisions;
  if (sc.pad_profile) {
    try {
      sim::SelectPadProfile(model, *sc.pad_profile);
    } catch (const InvalidArgument& e) {
      throw ConfigError(sc.file + ": sim.pad_profile: " + e.what() + " in " + cfg.bench_file);
    }
  }
  if (sc.object_yaw_rad) model.object.yaw_rad = *sc.object_yaw_rad;
  if (sc.object_mass_kg) model.object.mass_kg = *sc.object_mass_kg;
  if (sc.object_friction) model.object.material.mu = *sc.object_friction;
  try {
    if (sc.object_radius_m) sim::ResizeObject(model, *sc.object_radius_m);
    if (sc.object_half_extents_m) sim::ResizeObject(model, *sc.object_half_extents_m);
  } catch (const InvalidArgument& e) {
    throw ConfigError(sc.file + ": sim.object_radius / object_half_extents: " + e.what());
  }
  if (sc.object_stiffness_n_m) {
    auto& m = model.object.material;
    m.damping_n_s_m *= std::sqrt(*sc.object_stiffness_n_m / m.stiffness_n_m);
    m.stiffness_n_m = *sc.object_stiffness_n_m;
  }
  if (sc.pad_noise_sigma_v) model.pads.noise_sigma_v = *sc.pad_noise_sigma_v;
  return model;
}

// Perturbation: true joint = believed + δ, so the true motors are C⁻¹δ further
// along than the encoders say; the fixed `zero_offset_error` reads the other way.
void ShiftEncoderZeros(const Scenario& sc, const control::BenchJoints& offsets,
                       sim::SimModel* model) {
  for (std::size_t a = 0; a < model->bench.drive.size(); ++a) {
    auto& drive = model->bench.drive[a];
    auto& enc = drive.encoders;
    const Vector6 dm = drive.coupling.MotorFromJoint() * offsets[a];
    for (std::size_t j = 0; j < 6; ++j) {
      const int i = static_cast<int>(j);
      enc.zero_counts[j] +=
          enc.sign[j] * enc.counts_per_rad[j] * (sc.zero_offset_error_rad[a][i] - dm[i]);
    }
  }
}

}  // namespace

ScenarioSetup MakeScenarioSetup(const Scenario& sc) {
  DaemonConfig cfg = ScenarioDaemonConfig(sc);
  sim::SimModel model = ScenarioBenchModel(sc, cfg);
  const control::BenchJoints offsets =
      DrawZeroOffsets(cfg.seed, sc.perturb_zero_offset_rad.value_or(0.0));
  ShiftEncoderZeros(sc, offsets, &model);
  // TEST-ONLY (feasibility): the controller is told a fraction of the truth.
  if (sc.oracle_zero_offset_fraction)
    for (std::size_t a = 0; a < offsets.size(); ++a)
      cfg.calibration.initial_offsets_rad[a] += *sc.oracle_zero_offset_fraction * offsets[a];
  return {std::move(cfg), std::move(model), offsets};
}

ScenarioRig::ScenarioRig(const Scenario& sc)
    : setup_(MakeScenarioSetup(sc)),
      node_(std::make_shared<comms::LcmNode>("memq://")),
      daemon_(setup_.daemon, node_, &setup_.model) {
  if (sc.cube_orientation) daemon_.set_cube_orientation_source(*sc.cube_orientation);
}

}  // namespace tactus::app
