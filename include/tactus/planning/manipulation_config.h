#pragma once
/// @file
/// The manipulation planner's options (config/manipulation.yaml, `LoadManipulationConfig`): release
/// checks, arm capsules, how a reconfiguration rolls, sampling speeds; plain structs with the
/// seed's defaults. Part of `tactus/planning/manipulation.h`; docs/manipulation.md.

#include <string>
#include <vector>

#include "tactus/core/types.h"
#include "tactus/planning/steering.h"

namespace tactus::planning {

/// Capsule model of an arm for clearance checks, from the kinematic chain
/// (seed 5.7's kinematic simulation existed for this): a column from the
/// station origin to the shoulder point, the upper arm from the shoulder to
/// the elbow (axis 3, on the y = 0 plane of the zero pose), the elbow offset
/// l3 − l1 along axis 3, the forearm down to the wrist centre, the finger from
/// the wrist centre to the finger centre F, and the fingertip ball at F
/// (radius r_f). Radii are config (config/manipulation.yaml).
struct ArmGeometry {
  double column_radius_m = 0.10;
  double upper_arm_radius_m = 0.08;
  double elbow_radius_m = 0.07;
  double forearm_radius_m = 0.05;
  double finger_radius_m = 0.0127;
};

/// A piece of the bench's furniture the arms must clear: an axis-aligned box
/// in the palm frame (config/manipulation.yaml, `checks.fixtures`).
struct FixtureBox {
  enum class Under : unsigned char { kAny, kBall, kCube };
  std::string name;  ///< named in refusals, e.g. "ball stand"
  Under under = Under::kAny;  ///< on the bench with this object only
  Vector3 centre_P = Vector3::Zero();
  Vector3 half_extents_m = Vector3::Zero();
};

struct PlanCheckOptions {
  double max_joint_speed_rad_s = 1.0;
  double shoulder_margin_sine = 0.05;  ///< |sin| margins on the IK branch indicators
  double elbow_margin_sine = 0.05;
  double wrist_margin_sine = 0.05;
  ArmGeometry arm;
  double min_arm_clearance_m = 0.01;    ///< between any two parts of different arms
  double min_object_clearance_m = 0.0;  ///< between arm links (not the tip ball) and the object
  /// The bench's furniture and the platform plane z = platform_z_m: arm links
  /// keep min_fixture_clearance_m from them, tip balls stay out of them.
  std::vector<FixtureBox> fixtures;
  double platform_z_m = 0.0;
  double min_fixture_clearance_m = 0.0;
};

/// How a reconfiguration is planned and executed (config/manipulation.yaml,
/// `reconfiguration`). The defaults reproduce the seed's method: one SUPCI
/// run to the full target, constant rolling speed.
struct ReconfigurationOptions {
  /// Split the move into n equal sub-moves, each steered to the iterative
  /// tolerance before the next: each pass's bracket flows shrink to
  /// ε ≈ (h/n)^{1/3} (smaller excursions of the fingertip, hence the wrist),
  /// at the price of about n^{2/3} times the rolling.
  int sub_moves = 1;
  /// Passes allowed for each sub-move but the last (0: as many as
  /// `iterative.max_iterations`, each steered to the tolerance, the seed's
  /// rule). The waypoints are absolute, so a sub-move that stops short is
  /// corrected by the next one's pass, which aims from where it ended; only
  /// the last sub-move must reach the tolerance. A correction pass costs
  /// nearly as much rolling as a full one (ε ∝ h^{1/3}), so 1 saves most of
  /// the rolling.
  int intermediate_passes = 0;
  /// Turns of the ball's chart about the rolling finger's contact direction
  /// [rad] to re-plan with, in order, when a roll from a measured grasp is
  /// refused (the daemon's rolling reconfiguration). The rolling inputs ω_x,
  /// ω_y are taken in the chart's frames, so SUPCI's path on the ball — and
  /// whether it takes the wrist near a singularity — depends on the chart;
  /// the start and the target contact do not. Empty: no retry.
  std::vector<double> retry_chart_turns_rad;
  /// Fraction of the way the finger's own coordinates (u_f, v_f, ψ) go back
  /// to the target's, in [0, 1]: 1 is the seed's full return; 0 leaves them
  /// where rolling the object coordinates (u_o, v_o) straight to the target
  /// would put them (first order, from g₁, g₂ at the start); between, the
  /// target's finger coordinates are interpolated. The object coordinates
  /// always go to the target.
  double finger_return = 1.0;
  /// Slow the rolling, sample by sample, so that no joint exceeds
  /// `speed_fraction` · checks.max_joint_speed_rad_s (never faster than
  /// rolling_speed_rad_s). Off: constant rolling speed (the seed).
  bool limit_joint_speed = false;
  double speed_fraction = 0.9;  ///< in (0, 1]
  /// Cheap IK per sample: solve only the previous sample's branch, falling
  /// back to all eight branches and NearestSolution when that branch is gone,
  /// needs a step over the continuity guard, or has an indicator below
  /// `single_branch_min_sine` (near a singular set another branch may be
  /// nearer). Same joints as the full IK otherwise (bit-identical).
  bool single_branch_ik = true;
  double single_branch_min_sine = 0.05;
  /// Sample spacing of reconfiguration plans [s]; 0: `sample_period_s` of
  /// the options (as fixed-point plans). The streamer uses the plan's spacing
  /// as its DT (2ⁿ servo samples; control::BenchTrajectory::segment_time_s).
  double sample_period_s = 0.0;
  /// Samples next to a segment switch, and the first and last, move no
  /// joint faster than ½ · this · Δt, so that the joints' velocity change
  /// across a switch, from rest at the start and to rest at the end, is at
  /// most this over one sample period [rad/s²] (the streamer's acceleration
  /// check; needs limit_joint_speed). 0: not limited (the seed).
  double max_joint_accel_rad_s2 = 0.0;
  /// Largest distance [m] between the finger centre on the straight line in
  /// joint space between two samples (what the streamer's linear
  /// interpolation of motor counts makes the arm do) and on the rolled path,
  /// at the midpoint; the rolling per sample shrinks until it holds. 0: not
  /// checked (the seed).
  double max_interpolation_error_m = 0.0;
  int max_samples = 2000000;  ///< a plan longer than this is not built (kJointSpeed)
  /// Rolling on a cube's edge (the daemon, EdgeRollTarget): the planner
  /// rounds the edge to this radius [m] (ODE's box edge is sharp; the
  /// sphere-on-cylinder fields are regular for any ρ > 0 and become the
  /// sharp edge's hinge as ρ → 0), and refuses a roll whose contact comes
  /// within `edge_face_margin_rad` of a face (|φ| ≤ π/4 − margin) or within
  /// `edge_end_margin_m` of a corner.
  double edge_radius_m = 0.0005;
  /// How a roll on an edge is planned: false, the straight roll
  /// (PlanStraightRoll); true, SUPCI to its end (PlanReconfiguration).
  bool edge_supci = false;
  double edge_face_margin_rad = 0.0873;  // 5°
  double edge_end_margin_m = 0.0127;     // 0.5 in
};

struct ManipulationOptions {
  double sample_period_s = 1e-3;  ///< the streamer's 1 ms, or a DT spacing
  double object_angular_speed_rad_s = 0.05;
  double object_linear_speed_m_s = 0.01;
  double rolling_speed_rad_s = 0.2;  ///< |ω_x|, |ω_y| of the rolling finger
  bool hold_theta6 = true;           ///< PCwF/SF redundancy: θ̇6 = 0 (seed 5.2)
  /// PCwF/SF fixed-point plans: the finger may not roll on the object
  /// (`FixedContactRates` no_rolling; SF becomes CF's rigid hold). False is
  /// the seed's least-norm orientation, with which the ball is rolled along.
  bool no_rolling = true;
  SteeringOptions steering;
  IterativeOptions iterative;  ///< reconfiguration: tolerance in the state norm
  ReconfigurationOptions reconfiguration;
  PlanCheckOptions checks;
  /// The default ball grasp for tools (seed C.1, 5.12): radius, centre in P, squeeze.
  double ball_radius_m = 0.10795;
  Vector3 ball_centre_P_m = Vector3(1.1938, 1.1938, 0.32004);
  double squeeze_m = 0.01905;
};

/// Loads config/manipulation.yaml. @throws ConfigError naming file, field, value.
ManipulationOptions LoadManipulationConfig(const std::string& path);

}  // namespace tactus::planning
