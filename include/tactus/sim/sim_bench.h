#pragma once
/// @file
/// The simulated test bed: four PUMA 560 fingers, an object on its support and gravity in one ODE
/// world, stepped once per servo sample (TM; SI units, palm frame P; seed 5.1). One thread at a
/// time; StepSample is real-time safe. Sample order, dynamics, determinism: docs/sim.md.

#include <array>
#include <cstdint>
#include <string>
#include <memory>

#include "tactus/core/types.h"
#include "tactus/sim/pads.h"
#include "tactus/sim/servo.h"
#include "tactus/sim/sim_model.h"

namespace tactus::sim {

/// What really happens at one fingertip (ground truth).
struct FingerContactTruth {
  bool touching_object = false;  ///< an ODE contact with the object
  bool touching_static = false;  ///< contact with platform or support
  double normal_force_n = 0.0;   ///< object's normal force on the tip
  /// Where the tip touches the object (palm frame): the contact pressing
  /// hardest, or the first found where none presses; zero when not touching.
  Vector3 p_contact_P = Vector3::Zero();
  /// Total wrench on the fingertip from every contact, [f; τ] in palm
  /// coordinates, τ about the palm origin [N, N m].
  Wrench W_tip_P = Wrench::Zero();
  PadForces pad_forces_n{};           ///< true pad loads before the sensor
  Pose X_PF_ball = Pose::Identity();  ///< the tip ball as ODE has it (axes of f)
};

/// What an arm link (not the tip ball) touched this sample (docs/sim.md,
/// "Link collisions").
enum class LinkContactWith : unsigned char { kObject, kSupport, kPlatform, kFixture, kLink, kTip };

struct LinkContactTruth {
  int arm = -1;   ///< 0-based
  int link = -1;  ///< index into SimModel::link_shapes
  LinkContactWith with = LinkContactWith::kObject;
  int other_arm = -1;   ///< kLink, kTip: the other arm
  int other = -1;       ///< kLink: its link index; kFixture: the fixture index
  double depth_m = 0.0;  ///< deepest penetration ODE found this sample
  Vector3 p_P = Vector3::Zero();  ///< the deepest contact point
};
inline constexpr int kMaxLinkContacts = 16;

/// "arm 2 link3 - object", "arm 1 finger - arm 3 link2", ... (arms 1-based).
std::string DescribeLinkContact(const SimModel& model, const LinkContactTruth& c);

struct GroundTruth {
  Pose X_PO = Pose::Identity();  ///< object pose
  Twist V_PO = Twist::Zero();    ///< [v of its centre; ω], palm frame
  std::array<FingerContactTruth, kNumArms> fingers{};
  int support_contacts = 0;  ///< object–support/platform contacts
  double support_normal_force_n = 0.0;
  /// Link contacts this sample, one per pair (the first kMaxLinkContacts;
  /// link_contact_count counts them all).
  std::array<LinkContactTruth, kMaxLinkContacts> link_contacts{};
  int link_contact_count = 0;
};

class SimBench {
 public:
  /// Builds the ODE world (allocates everything stepping needs) with the arms
  /// at `model.initial_joints`, servos on and holding, the object at rest on
  /// its support. @throws InvalidArgument for an inconsistent model.
  SimBench(const SimModel& model, std::uint64_t seed);
  ~SimBench();
  SimBench(SimBench&&) noexcept;
  SimBench& operator=(SimBench&&) noexcept;
  SimBench(const SimBench&) = delete;
  SimBench& operator=(const SimBench&) = delete;

  const SimModel& model() const;

  // --- the board surface (what SimBoard adapts) ---
  /// Axis `axis` (0..7 = A..H) of board `board` (0..2), per the wiring.
  ServoAxis& axis(int board, int axis);
  const ServoAxis& axis(int board, int axis) const;
  /// The axis driving motor `joint` (0..5) of arm `arm` (0..3).
  ServoAxis& motor(int arm, int joint);
  const ServoAxis& motor(int arm, int joint) const;
  /// Analog input `channel` (0..7) of board `board`, volts after the ADC.
  double analog_volts(int board, int channel) const;
  std::int16_t analog_code(int board, int channel) const;
  /// Samples stepped since construction (the board's sample counter).
  std::uint64_t sample_count() const;
  double time_s() const;

  /// Advances one servo sample (TM). Real-time safe: tactus code does not
  /// allocate; ODE uses its own arenas, reserved during construction.
  void StepSample();
  void StepSamples(int n);

  // --- set-up (not real-time) ---
  /// Puts the arms at rest at `q` (joint angles), servos on holding there.
  void ResetArms(const std::array<JointVector, kNumArms>& q);
  /// Puts the object at rest at its support.
  void ResetObject();

  // --- ground truth and health (tests and reports only) ---
  /// Ground truth: a controller must see only what the boards report.
  const GroundTruth& truth() const;
  JointVector joints(int arm) const;            ///< θ [rad]
  JointVector joint_velocities(int arm) const;  ///< θ̇ [rad/s]
  JointVector motor_angles(int arm) const;      ///< m at joint scale [rad]
  Pose X_Pf(int arm) const;                     ///< fingertip pose in the palm
  /// ODE messages (warnings) seen so far, and the last one's text.
  int ode_message_count() const;
  const char* last_ode_message() const;
  /// Contacts dropped because the per-step contact buffer was full.
  int dropped_contacts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactus::sim
