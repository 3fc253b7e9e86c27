#pragma once
/// @file
/// tactusd's configuration (`config/tactusd.yaml`), loaded and validated once.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tactus/comms/command_codec.h"
#include "tactus/control/move_planner.h"
#include "tactus/control/supervisor.h"
#include "tactus/control/timing.h"
#include "tactus/kinematics/zero_offset_calibration.h"

namespace tactus::app {

/// Section `calibration` (optional): the arms' joint zero offsets, loaded at
/// start and estimated by touch with the `calibrate` command (docs/calibration.md).
struct CalibrationSettings {
  std::string load_file;  ///< resolved; applied at start ("" none)
  std::string save_file;  ///< resolved; `calibrate` writes its result here ("" nowhere)
  /// Applied to the controller's encoders at start: true − believed joint [rad]
  /// (from `load_file`; zero without one).
  kinematics::BenchZeroOffsets initial_offsets_rad = [] {
    kinematics::BenchZeroOffsets z;
    for (auto& q : z) q.setZero();
    return z;
  }();
  Vector3 ball_centre_P_m = Vector3::Zero();  ///< nominal centre on its stand, palm frame
  /// The touches: contact direction on the ball (azimuth about the station's
  /// z from its x axis, elevation above the station's x–y plane) and the
  /// fingertip's roll about its x axis, per arm in its station frame [rad].
  std::vector<Vector3> touches_rad;
  double standoff_m = 0.0127;  ///< a probe starts this far off the nominal sphere
  double transit_m = 0.0254;   ///< moves between touches at this distance off it
  kinematics::ZeroOffsetPrior prior;  ///< centre, distance filled at start
  int max_iterations = 20;
  double max_rms_residual_m = 0.0005;  ///< touches that fit worse are refused, not applied
  control::CalibrateConfig routine;  ///< steps, threshold, travel (start poses filled at start)
};

/// Reads a calibration file (`zero_offsets_rad` or `_deg`: 24 numbers, arm by
/// arm). @throws ConfigError naming the file, the field and the value.
kinematics::BenchZeroOffsets LoadZeroOffsetsFile(const std::string& path);
/// Writes one (what LoadZeroOffsetsFile reads), with `comment` lines on top.
/// @throws Error when the file cannot be written.
void SaveZeroOffsetsFile(const std::string& path, const kinematics::BenchZeroOffsets& offsets,
                         const std::string& comment);

struct DaemonConfig {
  std::string file;
  std::string backend = "sim";  ///< sim (ODE bench) | fake (ideal boards) | galil
  std::uint64_t seed = 1;
  /// backend galil: host:port of boards 1..3 and the reply timeout.
  std::array<std::string, 3> galil_hosts{};
  std::array<std::uint16_t, 3> galil_ports{};
  double galil_reply_timeout_s =
      0.2;                        ///< the simulation's seed (noise); a run is reproducible from it
  std::string mode = "lockstep";  ///< lockstep | realtime
  std::string bench_file;         ///< resolved path of testbed.yaml
  std::string boards_file;        ///< resolved path of boards.yaml
  std::string haptics_file;       ///< resolved path of haptics.yaml
  std::string manipulation_file;  ///< resolved path of manipulation.yaml
  double rate_hz = 1000.0;
  control::OverrunPolicy overrun;
  control::RealtimeConfig realtime;
  control::StreamerConfig streamer;
  control::MovePlannerConfig planner;
  control::SupervisorConfig supervisor;  ///< home/acquire filled from the bench
  std::string acquire_object = "ball";
  /// The acquisition entry (testbed.yaml `acquisition`) the fingers close
  /// from, e.g. cube_edge; empty: the one named after `acquire_object`.
  std::string acquire_grasp;
  const std::string& AcquireGrasp() const {
    return acquire_grasp.empty() ? acquire_object : acquire_grasp;
  }
  bool acquire_close = true;
  std::string acquire_controller_file;  ///< resolved path of the slip controller
  /// Per object or grasp (`acquire.object_controllers`, e.g. cube:
  /// fuzzy/slip_cube.yaml): the slip controller used for that grasp or
  /// object instead of `acquire_controller_file` (seed 5.3: one per object).
  std::map<std::string, std::string> acquire_object_controller_files;
  /// The slip controller for the grasp, else its object, else `acquire_controller_file`.
  const std::string& ControllerFileFor(const std::string& grasp, const std::string& object) const {
    for (const std::string* key : {&grasp, &object}) {
      const auto it = acquire_object_controller_files.find(*key);
      if (it != acquire_object_controller_files.end()) return it->second;
    }
    return acquire_controller_file;
  }
  double acquire_tolerance_m = 0.00127;
  double acquire_gain = 1.0;
  /// The object's mass the slip controller's weight input is told, when its
  /// controller has one (`acquire.object_mass_kg`; set-parameter
  /// object_mass_kg changes it) [kg].
  double acquire_object_mass_kg = 0.3;
  /// What a slip controller with a `compliance` input is told until the
  /// acquire measures it (`acquire.object_compliance_mm_per_v`; set-parameter
  /// object_compliance_mm_per_v) [m/V], and whether the acquire measures it
  /// (`acquire.measure_compliance`; set-parameter measure_compliance).
  double acquire_object_compliance_m_per_v = 0.004;
  bool acquire_measure_compliance = true;
  /// Per object or grasp (`acquire.object_gains`, e.g. cube_edge: 0.15),
  /// instead of `acquire_gain`: an edge loads the pads more steeply than a
  /// face, and the face's gain limit-cycles there.
  std::map<std::string, double> acquire_object_gains;
  double GainFor(const std::string& grasp, const std::string& object) const {
    for (const std::string* key : {&grasp, &object}) {
      const auto it = acquire_object_gains.find(*key);
      if (it != acquire_object_gains.end()) return it->second;
    }
    return acquire_gain;
  }
  int acquire_max_iterations = 25;
  double acquire_travel_limit_m = 0.0508;
  double acquire_lift_m = 0.127;
  control::ManipulateConfig manipulate;  ///< section `manipulate`
  CalibrationSettings calibration;       ///< section `calibration`
  std::string lcm_url;
  std::string channel_prefix;
  double status_rate_hz = 20.0;
  comms::CommandLimits command_limits;
  bool watchdog = true;
};

/// @throws ConfigError naming the file, the field and the value.
DaemonConfig LoadDaemonConfig(const std::string& path);

}  // namespace tactus::app
