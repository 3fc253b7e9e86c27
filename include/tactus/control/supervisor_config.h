#pragma once
/// @file
/// The supervisor's configuration, set up once by the daemon from config/:
/// its limits, the acquisition, the manipulation sequence and calibration by
/// touch. Plain data; SI units.

#include <array>
#include <cstdint>

#include "tactus/control/trajectory.h"
#include "tactus/core/types.h"
#include "tactus/fuzzy/engine.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/kinematics/puma560_model.h"

namespace tactus::control {

/// When the pads' own health faults (PadMonitor, monitors.h).
struct PadHealthConfig {
  /// An implausible reading latches after this long in a row [s] (one sample is not a wire).
  double fault_confirm_s = 0.01;
  /// A loaded pad whose reading has not changed by one count for this long [s], while its
  /// finger was moved by at least `stuck_motion_rad` at some joint, is stuck. 0: not checked.
  double stuck_after_s = 1.0;
  double stuck_motion_rad = 0.0175;
  /// A new saturation episode (an event) only after this long without one [s].
  double saturation_quiet_s = 1.0;
};

struct SupervisorConfig {
  double lease_timeout_s = 0.25;                  ///< motion lease (heartbeat) timeout
  /// In holding, how long after its last command the lease holder alone may resume or start a
  /// motion; after that any client may (a holder killed mid-motion locks no one out).
  double holding_lease_s = 10.0;
  std::int32_t max_position_error_counts = 2000;  ///< |TE| that faults
  BenchJoints home{};                             ///< joint angles of "home" (zero offsets)
  BenchJoints acquire{};                          ///< approach pose for acquire
  /// Joint limits that every move target must respect [rad] (from the URDF).
  JointVector lower_rad = JointVector::Constant(-1e9);
  JointVector upper_rad = JointVector::Constant(1e9);
  /// A fingertip force above this halts every axis and latches a fault [N].
  double max_fingertip_force_n = 40.0;
  /// A motion whose plan has not come this long after it was asked gives up, as if the plan
  /// had been refused [s] (a planner thread stuck in a search never hangs a motion).
  double plan_timeout_s = 5.0;
  PadHealthConfig pads;
};

/// The seed's acquisition (C.8, 5.3): after the approach, each finger closes
/// along its fingertip x-axis by the slip controller's Δ (inputs: the
/// finger's largest pad voltage and its fingertip's station-frame x), one
/// small move at a time, until every |Δ| is below the tolerance; then all
/// fingers lift the object. Disabled (acquire = approach only) while
/// `controller` is null.
struct AcquireConfig {
  const kinematics::Puma560Model* model = nullptr;
  /// Inputs "force" [V] and a position [m], output Δ [m]. The position is
  /// the seed's fingertip station x (`PositionInput::kStationX`) or the
  /// depth past the expected contact (`kDepth`, seed 6.4.2's "position
  /// difference"; docs/fuzzy.md).
  const fuzzy::Controller* controller = nullptr;
  fuzzy::Workspace* workspace = nullptr;  ///< preallocated for `controller`
  enum class PositionInput : std::uint8_t { kStationX, kDepth };
  PositionInput position_input = PositionInput::kStationX;
  /// The controller's optional inputs after force and position (seed 6.4.2:
  /// "the object's weight and compliance as inputs"), by index; -1 when the
  /// controller does not have it (the daemon checks the names).
  int weight_input = -1;
  int compliance_input = -1;
  /// The weight input: the object's weight [N], what the daemon is told
  /// (set-parameter object_mass_kg).
  double object_weight_n = 0.0;
  /// The compliance input [m/V]: what the daemon is told
  /// (set-parameter object_compliance_mm_per_v) until the acquire has
  /// measured it (`measure_compliance`: from the widths of the opposite
  /// finger pairs against their pad voltages while they close,
  /// `contact::GraspComplianceFit`); the measurement then stands until the
  /// next acquire.
  double object_compliance_m_per_v = 0.0;
  bool measure_compliance = true;
  /// For the seed's compliance index (reported, not an input): the object's
  /// centre-to-surface distance along the approach and whether it is a
  /// sphere (else a flat face, seed eq. 3.29).
  double object_radius_m = 0.0;
  bool object_is_sphere = true;
  /// Station → palm poses (the finger pairs' widths, the depth input's centre).
  std::array<Pose, kFingers> X_PS{};
  std::array<double, kFingers> tip_radius_m{};
  /// kDepth: the object's nominal resting centre, and each finger's
  /// centre-to-centre distance at touch (surface distance along the
  /// approach + r_f). depth = distance − |F − c|, F the finger centre, c the
  /// centre moved by the lift and the translations since.
  Vector3 centre_P = Vector3::Zero();  ///< the nominal resting centre, palm frame
  std::array<double, kFingers> touch_distance_m{};
  kinematics::IkOptions ik;
  double tolerance_m = 0.00127;  ///< |Δ| < 0.05 in ends the closing (seed 5.3)
  /// Fraction of Δ applied per step. The seed applied all of it (gain 1),
  /// which limit-cycles on a stiff object (±0.83 in, in and out); < 1 converges.
  double gain = 1.0;
  int max_iterations = 25;
  double travel_limit_m = 0.0508;  ///< 2 in past the approach with no pad loaded: fault
  double lift_m = 0.127;           ///< 5 in (seed C.8)
};

/// The manipulation sequence (seed 5.13, Figs. 5.27–5.29; docs/manipulation.md): a rotate
/// command larger than the step is done as fixed-point steps of at most
/// `max_step` with a reconfiguration of every finger back to its home
/// contact between steps; release lowers the object and opens the hand.
struct ManipulateConfig {
  enum class Reconfigure : std::uint8_t {
    kNone,     ///< fixed-point steps back to back (stops at the arms' limits)
    kRegrasp,  ///< one finger at a time: back off, return to its home pose, close under the slip
               ///< controller
    kRolling,  ///< one finger at a time rolls back to its home contact by Lie brackets (the
               ///< planner's checked reconfiguration, seed 5.12) while the others hold, then
               ///< (closed loop) closes under the slip controller
  };
  Reconfigure reconfigure = Reconfigure::kRegrasp;
  /// Rolling: which fingers roll home together (seed 6.4.3 rolled one at a
  /// time and named rolling them together as the way to speed it up).
  enum class RollGroup : std::uint8_t {
    kOne,           ///< one finger at a time, the others holding
    kOppositePair,  ///< a finger and its opposite together, the perpendicular pair holding
    kHand,          ///< every finger of the hand at once (no finger holds still)
  };
  RollGroup roll_group = RollGroup::kOne;
  /// A roll the planner refuses is replaced by a regrasp of that finger (a
  /// four-finger hand). False: the rotation stops there, the object held —
  /// the daemon's choice for the cube held on its edges, where a regrasp
  /// drops it (docs/results.md "Rolling on the cube's edges").
  bool regrasp_refused_rolls = true;
  /// Which fingers regrasp between steps (decision 59). A regrasping finger
  /// goes back to its home pose, which meets the object as at the acquire
  /// only where the object's turn since then brings a face back square to
  /// it: any turn for a ball. kSquareFaces, the daemon's choice for the cube
  /// held on its faces (square to the palm axes, as the face acquisition
  /// grasps it): a finger regrasps only if its home approach is within
  /// `regrasp_square_tolerance_rad` of a face normal of the turned cube (a
  /// finger on the rotation axis always; every finger at a turn in the
  /// cube's symmetry group). Otherwise its home pose meets a face
  /// obliquely, off the opposite finger's normal, and the cube turns under
  /// the closing finger and drops (docs/results.md "Regrasping on the cube's
  /// faces"); that finger is carried on to the next step as it is, and a
  /// refused roll of it stops the rotation, the cube held.
  enum class RegraspAt : std::uint8_t { kAnyTurn, kSquareFaces };
  RegraspAt regrasp_at = RegraspAt::kAnyTurn;
  double regrasp_square_tolerance_rad = 0.03490658503988659;  ///< 2°
  /// The names of Reconfigure's and RollGroup's values in their order (config
  /// and scenario files); the index is also set-parameter's code.
  static constexpr std::array<const char*, 3> kReconfigureNames{"none", "regrasp", "rolling"};
  static constexpr std::array<const char*, 3> kRollGroupNames{"one", "opposite_pair", "hand"};
  double default_max_step_rad = 0.5235987755982988;  ///< when the command gives none: 30°
  double retract_m = 0.0254;       ///< regrasp: back off 1 in along -x of the fingertip
  double release_open_m = 0.0508;  ///< release: open 2 in along -x after lowering
  /// Drop suspected when fewer than two of the fingers expected to hold the
  /// object (all but a regrasping one) feel it for this long [s].
  double drop_confirm_s = 0.3;
  /// Each finger's opposite across the object (0-based; the seed's bench:
  /// 1-2 and 3-4 face each other). The other two fingers of the hand are the
  /// regrasping finger's perpendicular pair.
  std::array<std::uint8_t, 4> opposite{1, 0, 3, 2};
  /// While a finger regrasps, its perpendicular pair presses this much
  /// further in along their x axes (more normal force, so friction carries
  /// the opposite finger's unbalanced push and the weight), and relaxes after.
  double regrasp_squeeze_m = 0.0;
  /// ... and its opposite backs off this much (less unbalanced push), coming
  /// back when the regrasping finger has closed.
  double regrasp_relieve_m = 0.0;
  /// Close every finger under the slip controller after each step, before
  /// the regrasps (seed 5.13's slip check). Off by default: on the simulated
  /// bench it left lighter grips and more drops (docs/results.md).
  bool slip_check_after_step = false;
  /// Face switch (seed 6.3.2): the rolling finger's pads must read "edge"
  /// (top row unloaded, bottom row loaded) this long in a row, after they
  /// have read "face" in the same roll, before the roll stops for the pivot [s].
  double edge_confirm_s = 0.02;
  /// Face switch: an approach that ends with the pads still on the face and
  /// no edge felt goes on this many more times, each the planner's overshoot
  /// further (the edge lies higher than the planner's cube says: with zero
  /// offsets the placement can land millimetres low). 0: the seed's one try.
  int edge_approach_retries = 1;
};
const char* ReconfigureName(ManipulateConfig::Reconfigure r);

/// Touch poses per finger that `calibrate` can visit.
inline constexpr int kMaxCalibrationTouches = 16;

/// Joint zero-offset calibration by touch (`calibrate`, docs/calibration.md;
/// seed 3.7 and its conclusion): before acquiring, the ball on its stand is
/// touched by every finger of the command's mask at each touch pose in turn.
/// Per touch: all those fingers move to the pose's transit point (off the
/// ball), then to its start (nearer, the fingertip aimed at the nominal
/// centre), then step along their x axes — coarse steps, one step back at
/// the first feel, then fine steps — each stopping where its pads first feel
/// the ball (a guarded move, like acquire's closing); the joints measured by
/// the encoders there are recorded and the finger backs off. After the last
/// touch the fingers return to the first transit point and the planner
/// thread estimates the offsets (kinematics::EstimateZeroOffsets); the
/// daemon applies them to the drives before the supervisor hears back.
struct CalibrateConfig {
  int touches = 0;  ///< touch poses (0: calibrate is not available)
  /// Probe start joints of every finger, per touch pose (from config at set-up).
  std::array<BenchJoints, kMaxCalibrationTouches> start{};
  double transit_back_m = 0.0127;  ///< transit point: this far back from the start along −x
  /// After the last touch the fingers return in front of the ball, to the
  /// first touch's start this far back along −x: far enough that the joint
  /// move there from the last touch's transit clears the ball.
  double return_back_m = 0.0635;
  double coarse_step_m = 0.0015;
  double fine_step_m = 0.0002;
  /// A finger that has stepped this far past its start without feeling
  /// anything skips this touch (the touch is not recorded).
  double max_travel_m = 0.025;
  double threshold_v = 0.1;  ///< felt: the finger's largest pad voltage at or above this
  double settle_s = 0.05;    ///< after each step, wait this long before reading the pads
};

}  // namespace tactus::control
