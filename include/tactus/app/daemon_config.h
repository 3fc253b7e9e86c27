#pragma once
/// @file
/// tactusd's configuration (`config/tactusd.yaml`), loaded and validated once.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tactus/board/galil_tcp_board.h"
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
  double standoff_m = 0.0127;         ///< a probe starts this far off the nominal sphere
  double transit_m = 0.0254;          ///< moves between touches at this distance off it
  kinematics::ZeroOffsetPrior prior;  ///< centre, distance filled at start
  int max_iterations = kinematics::kDefaultZeroOffsetIterations;
  double max_rms_residual_m = 0.0005;  ///< touches that fit worse are refused, not applied
  control::CalibrateConfig routine;    ///< steps, threshold, travel (start poses filled at start)
};

/// Reads a calibration file (`zero_offsets_rad` or `_deg`: 24 numbers, arm by
/// arm). @throws ConfigError naming the file, the field and the value.
kinematics::BenchZeroOffsets LoadZeroOffsetsFile(const std::string& path);
/// Writes one (what LoadZeroOffsetsFile reads), with `comment` lines on top.
/// @throws Error when the file cannot be written.
void SaveZeroOffsetsFile(const std::string& path, const kinematics::BenchZeroOffsets& offsets,
                         const std::string& comment);

/// `backend`: which boards the control tick drives (board_backend.h).
enum class BackendKind : std::uint8_t {
  kSim,    ///< the simulated bench, advanced one period per tick
  kFake,   ///< ideal boards, advanced one period per tick
  kGalil,  ///< real boards: they keep their own time
};
inline constexpr std::array<const char*, 3> kBackendNames{"sim", "fake", "galil"};
/// `mode`: virtual time (scenarios, tests) or the wall clock (clients).
enum class RunMode : std::uint8_t { kLockstep, kRealtime };
inline constexpr std::array<const char*, 2> kRunModeNames{"lockstep", "realtime"};
/// `supervisor.acquire_object`: the objects the planner can hold.
enum class AcquireObject : std::uint8_t { kBall, kCube };
inline constexpr std::array<const char*, 2> kAcquireObjectNames{"ball", "cube"};
/// The config file's name of each value (the summary, stderr lines).
const char* BackendName(BackendKind backend);
const char* RunModeName(RunMode mode);
const char* AcquireObjectName(AcquireObject object);
/// The value of that name (a command-line override), or nothing.
std::optional<BackendKind> BackendFromName(std::string_view name);
std::optional<RunMode> RunModeFromName(std::string_view name);
std::optional<AcquireObject> AcquireObjectFromName(std::string_view name);

/// Section `galil` (backend galil): host:port of boards 1..3 and the reply
/// timeout, the boards' own config (its defaults are the boards').
struct GalilSettings {
  std::array<board::GalilTcpConfig, 3> boards{};
};

/// Section `control`: the control tick and what its overruns do.
struct ControlSettings {
  double rate_hz = 1000.0;
  control::OverrunPolicy overrun;
};

/// The entry of `by_name` for the grasp, else for the object, else `fallback`.
template <class V>
const V& ForGraspOrObject(const std::map<std::string, V>& by_name, const std::string& grasp,
                          const std::string& object, const V& fallback) {
  for (const std::string* key : {&grasp, &object})
    if (const auto it = by_name.find(*key); it != by_name.end()) return it->second;
  return fallback;
}

/// The acquisition: `supervisor.acquire_object`/`acquire_grasp` and section
/// `acquire` (seed C.8, 5.3). The closing's defaults are control::AcquireConfig's.
struct AcquireSettings {
  AcquireObject object = AcquireObject::kBall;
  /// The acquisition entry (testbed.yaml `acquisition`) the fingers close
  /// from, e.g. cube_edge; empty: the one named after `object`.
  std::string grasp;
  std::string Grasp() const { return grasp.empty() ? AcquireObjectName(object) : grasp; }
  bool close = true;
  std::string controller_file;  ///< resolved path of the slip controller
  /// Per object or grasp (`acquire.object_controllers`, e.g. cube:
  /// fuzzy/slip_cube.yaml): the slip controller used for that grasp or
  /// object instead of `controller_file` (seed 5.3: one per object).
  std::map<std::string, std::string> object_controller_files;
  /// The slip controller for the grasp, else its object, else `controller_file`.
  const std::string& ControllerFileFor(const std::string& grasp_name,
                                       const std::string& object_name) const {
    return ForGraspOrObject(object_controller_files, grasp_name, object_name, controller_file);
  }
  double tolerance_m = control::AcquireConfig{}.tolerance_m;
  double gain = control::AcquireConfig{}.gain;
  /// The object's mass the slip controller's weight input is told, when its
  /// controller has one (`acquire.object_mass_kg`; set-parameter
  /// object_mass_kg changes it) [kg].
  double object_mass_kg = 0.3;
  /// What a slip controller with a `compliance` input is told until the
  /// acquire measures it (`acquire.object_compliance_mm_per_v`; set-parameter
  /// object_compliance_mm_per_v) [m/V], and whether the acquire measures it
  /// (`acquire.measure_compliance`; set-parameter measure_compliance).
  double object_compliance_m_per_v = 0.004;
  bool measure_compliance = control::AcquireConfig{}.measure_compliance;
  /// Per object or grasp (`acquire.object_gains`, e.g. cube_edge: 0.15),
  /// instead of `gain`: an edge loads the pads more steeply than a face, and
  /// the face's gain limit-cycles there.
  std::map<std::string, double> object_gains;
  double GainFor(const std::string& grasp_name, const std::string& object_name) const {
    return ForGraspOrObject(object_gains, grasp_name, object_name, gain);
  }
  int max_iterations = control::AcquireConfig{}.max_iterations;
  double travel_limit_m = control::AcquireConfig{}.travel_limit_m;
  double lift_m = control::AcquireConfig{}.lift_m;
};

/// Section `lcm`: where the daemon talks and how often it reports.
struct LcmSettings {
  std::string url;
  std::string channel_prefix;
  double status_rate_hz = 100.0;
  /// Each released plan on TACTUS_TRAJECTORY, in chunks of at most 60 KiB, paced.
  bool publish_trajectories = true;
};

/// Section `systemd`.
struct SystemdSettings {
  bool watchdog = true;  ///< WATCHDOG=1 pings while the control loop is alive
};

/// The whole file, one member per YAML section (docs/architecture.md §2);
/// the sections that are a lower layer's config are that layer's struct.
struct DaemonConfig {
  std::string file;
  BackendKind backend = BackendKind::kSim;
  std::uint64_t seed = 1;  ///< the simulation's seed (noise); a run is reproducible from it
  RunMode mode = RunMode::kLockstep;
  GalilSettings galil;
  std::string bench_file;         ///< resolved path of testbed.yaml
  std::string boards_file;        ///< resolved path of boards.yaml
  std::string haptics_file;       ///< resolved path of haptics.yaml
  std::string manipulation_file;  ///< resolved path of manipulation.yaml
  ControlSettings control;
  control::RealtimeConfig realtime;
  control::StreamerConfig streamer;
  control::MovePlannerConfig planner;
  control::SupervisorConfig supervisor;  ///< home/acquire filled from the bench
  AcquireSettings acquire;               ///< with supervisor.acquire_object/_grasp
  control::ManipulateConfig manipulate;
  CalibrationSettings calibration;
  LcmSettings lcm;
  comms::CommandLimits commands;
  SystemdSettings systemd;
};

/// @throws ConfigError naming the file, the field and the value.
DaemonConfig LoadDaemonConfig(const std::string& path);

}  // namespace tactus::app
