#pragma once
/// @file
/// The immutable description of the simulated test bed (seed 5.1, C.1), loaded once from the `sim`
/// section of `config/testbed.yaml`. SI units (encoders in counts); frames P palm, S station, f
/// fingertip. Every number's source: the YAML beside it and docs/sim.md, "Parameters and sources".

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tactus/core/hand.h"
#include "tactus/core/types.h"
#include "tactus/kinematics/bench.h"

namespace tactus::sim {

inline constexpr int kNumArms = kFingers;  // the hand's shape: core/hand.h
inline constexpr int kJointsPerArm = kJointsPerFinger;
inline constexpr int kNumBoards = kBoards;
inline constexpr int kAxesPerBoard = tactus::kAxesPerBoard;
inline constexpr int kAnalogPerBoard = 8;
inline constexpr int kPadsPerFinger = tactus::kPadsPerFinger;

/// How the arms are simulated (docs/sim.md "Arm dynamics").
enum class ArmDynamics {
  /// Arms are kinematic in ODE; each motor integrates its own reduced
  /// dynamics (reflected rotor inertia, link inertia about the axis, friction,
  /// gravity, Jᵀ × the finger's wrench). Only the tip balls (on compliant
  /// mounts) and the object are dynamic ODE bodies.
  kReduced,
  /// Every link is a dynamic ODE body on hinge joints; motor torques are
  /// applied at the hinges.
  kFull,
};

enum class OdeStepper { kQuick, kExact };
enum class ObjectShape { kSphere, kBox };
enum class SupportKind { kTripod, kPedestal };

/// Contact properties of one surface. A contact pair uses the series
/// stiffness and damping of its two surfaces, the geometric mean of their
/// friction coefficients, and the finger's spin friction.
struct SurfaceMaterial {
  double stiffness_n_m = 0.0;       ///< normal stiffness (ODE soft ERP/CFM)
  double damping_n_s_m = 0.0;       ///< normal damping
  double mu = 0.0;                  ///< Coulomb friction coefficient
  double spin_friction_m = 0.0;     ///< ODE rhoN: torsional torque per newton
  double rolling_friction_m = 0.0;  ///< ODE rho: rolling torque per newton
};

/// One link's inertia. The centre of mass is given at θ = 0 in station
/// coordinates; the inertia tensor is about the centre of mass, station axes
/// at θ = 0, and moves with the link.
struct LinkInertial {
  double mass_kg = 0.0;
  Vector3 p_SoLcm_S = Vector3::Zero();  ///< centre of mass at θ = 0 [m]
  Matrix3 I_Lcm_S = Matrix3::Zero();    ///< inertia about it [kg m²]
};

/// One joint's motor, values at the motor shaft.
struct MotorModel {
  double rotor_inertia_kg_m2 = 0.0;   ///< Jm
  double gear_ratio = 1.0;            ///< |G|, motor turns per joint turn
  double viscous_nm_s_rad = 0.0;      ///< B
  double coulomb_nm = 0.0;            ///< Tc (symmetric)
  double torque_per_volt_nm_v = 0.0;  ///< amplifier × torque constant
};

/// Galil-style servo filter of one axis (DMC-18x0 units, see servo.h).
struct ServoParams {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double integrator_limit_v = 9.998;  ///< IL
  double torque_limit_v = 9.998;      ///< TL
  double error_limit_counts = 16384;  ///< ER
  bool off_on_error = false;          ///< OE
};

struct ObjectModel {
  std::string name;
  ObjectShape shape = ObjectShape::kSphere;
  double radius_m = 0.0;                     ///< sphere radius
  Vector3 half_extents_m = Vector3::Zero();  ///< box half widths
  double mass_kg = 0.0;
  Vector3 p_PoOo_P = Vector3::Zero();  ///< resting centre on its support
  double yaw_rad = 0.0;  ///< resting turn about the palm's z (a box: 45° puts its edges to the fingers)
  SurfaceMaterial material;
  std::string support;  ///< name of a SupportModel
};

struct SupportModel {
  std::string name;
  SupportKind kind = SupportKind::kTripod;
  double seat_radius_m = 0.0;         ///< tripod: seat balls
  double seat_circle_radius_m = 0.0;  ///< tripod: circle of seat centres
  double post_half_width_m = 0.0;     ///< tripod: square post under the seats
  double half_width_m = 0.0;          ///< pedestal: square top
  SurfaceMaterial material;           ///< rigid; only mu is used from it
};

/// Pad geometry (seed C.9) and the sensor curve (docs/sim.md "Pads").
struct PadModel {
  double pad_radius_m = 0.0;
  std::array<double, kPadsPerFinger> du_m{};  ///< along the finger's z (u)
  std::array<double, kPadsPerFinger> dv_m{};  ///< along the finger's y (v)
  double sensitivity_v = 0.0;                 ///< volts at 1 N
  double exponent = 1.0;                      ///< V = s F^p
  double saturation_v = 0.0;
  double noise_sigma_v = 0.0;
  double adc_range_v = 10.0;
  int adc_bits = 16;
  double patch_reference_force_n = 10.0;  ///< Hertz scaling's match point
};

/// What the bench's pads do that the controller's pad model does not (docs/sim.md,
/// "Pad truth profiles"): a profile of `sim.pad_profiles`, chosen by `sim.pad_profile`
/// or a scenario's. All zero (`nominal`): the sensor curve as it is.
struct PadTruthModel {
  std::string name = "nominal";
  double gain_spread = 0.0;        ///< σ of each pad's gain factor, relative, drawn per seed
  double offset_spread_v = 0.0;    ///< σ of each pad's output offset [V], drawn per seed
  double hysteresis = 0.0;         ///< unloading reads high by this fraction of the recent peak
  double hysteresis_time_s = 5.0;  ///< the recent peak's memory (decay time)
  double creep_per_decade = 0.0;   ///< under a steady load the reading rises this much per decade
  double creep_time_s = 1.0;       ///< the creep law's time scale: 1 + c log10(1 + t/τ)
  double crosstalk = 0.0;          ///< each pad sees this fraction of its neighbours' force
  struct Pad {
    int finger = 0;  ///< 0-based
    int pad = 0;     ///< 0-based
  };
  std::vector<Pad> dead_pads;       ///< read their offset only
  std::vector<Pad> saturated_pads;  ///< read the saturation voltage
  bool nominal() const {
    return gain_spread == 0.0 && offset_spread_v == 0.0 && hysteresis == 0.0 &&
           creep_per_decade == 0.0 && crosstalk == 0.0 && dead_pads.empty() &&
           saturated_pads.empty();
  }
};

/// A static box bolted to the platform (test jigs, other benches).
struct FixtureModel {
  Vector3 p_PoBo_P = Vector3::Zero();
  Vector3 half_extents_m = Vector3::Zero();
  double mu = 0.5;
};

/// One collision shape of an arm link, from the URDF's `<collision>`
/// (docs/sim.md, "Link collisions").
struct LinkShape {
  enum class Kind : unsigned char { kConvex, kCylinder, kBox, kSphere };
  Kind kind = Kind::kConvex;
  Pose X_SoG_S = Pose::Identity();  ///< the shape's frame at θ = 0, in the station frame
  std::vector<Vector3> vertices;    ///< convex: hull vertices, shape frame [m]
  std::vector<std::array<int, 3>> faces;     ///< convex: triangles, outward
  double radius_m = 0.0;                     ///< cylinder (axis z), sphere
  double length_m = 0.0;                     ///< cylinder
  Vector3 half_extents_m = Vector3::Zero();  ///< box
};

/// An arm link's collision shapes and the joint that moves it.
struct LinkCollisionModel {
  std::string name;  ///< the URDF link
  int joint = 0;     ///< moves with joint 1..6; 0: the fixed base
  std::vector<LinkShape> shapes;
};

struct OdeSettings {
  OdeStepper stepper = OdeStepper::kQuick;
  int quick_iterations = 30;
  int full_quick_iterations = 80;
  double erp = 0.2;
  double cfm = 1e-9;
  double contact_surface_layer_m = 0.0;
  int max_contacts_per_pair = 4;
};

/// Which motor and which pad each board axis and analog input is wired to,
/// 0-based. The seed's map: board b drives joints b and b+3 of every arm;
/// axes 2k, 2k+1 are arm k; analog inputs 2k, 2k+1 read pads 2b, 2b+1 of
/// finger k (seed C.9).
struct SimWiring {
  struct ArmJoint {
    int arm = 0;
    int joint = 0;
  };
  struct FingerPad {
    int finger = 0;
    int pad = 0;
  };
  std::array<std::array<ArmJoint, kAxesPerBoard>, kNumBoards> axis{};
  std::array<std::array<FingerPad, kAnalogPerBoard>, kNumBoards> analog{};
};

/// The bench as plain data: tests copy it and change fields (e.g.
/// `model.dynamics = ArmDynamics::kFull`, `SelectObject(model, "cube")`).
struct SimModel {
  kinematics::BenchKinematics bench;  ///< arms, stations, tips, drives
  double sample_time_s = 1e-3;        ///< TM
  int physics_substeps = 1;
  ArmDynamics dynamics = ArmDynamics::kReduced;
  Vector3 gravity_P = Vector3(0.0, 0.0, -9.81);
  std::array<JointVector, kNumArms> initial_joints{};
  OdeSettings ode{};
  SimWiring wiring{};
  std::array<LinkInertial, kJointsPerArm> links{};  ///< links 1..6, no finger
  double finger_assembly_mass_kg = 0.0;             ///< at the tip-ball centre
  /// Reduced mode: spring–damper between the kinematic arm and the dynamic
  /// tip ball (all six directions, ODE fixed joint with soft ERP/CFM).
  double finger_mount_stiffness_n_m = 0.0;
  double finger_mount_damping_n_s_m = 0.0;
  std::array<MotorModel, kJointsPerArm> motors{};
  std::array<ServoParams, kJointsPerArm> servo{};
  SurfaceMaterial finger{};  ///< the active finger type
  std::string finger_type{};
  std::vector<std::pair<std::string, SurfaceMaterial>> finger_types{};
  ObjectModel object{};  ///< the active object
  std::vector<ObjectModel> objects{};
  std::vector<SupportModel> supports{};
  double platform_mu = 0.5;  ///< the platform plane z = 0
  std::vector<FixtureModel> fixtures{};
  /// Arm links collide with the object, its support, the platform, the
  /// fixtures and the other arms (docs/sim.md, "Link collisions"); off: only
  /// the tip balls collide (the behaviour before link collisions).
  bool link_collisions = true;
  std::vector<LinkCollisionModel> link_shapes{};  ///< the URDF's, every arm alike
  SurfaceMaterial link_material{};                ///< the links' painted metal
  PadModel pads{};
  PadTruthModel pad_truth{};                      ///< the active pad profile
  std::vector<PadTruthModel> pad_profiles{};

  const SupportModel& Support(const std::string& name) const;
};

/// Loads `config/testbed.yaml` (kinematics and the `sim` section).
/// @throws ConfigError naming file, line, field and value.
SimModel LoadSimModel(const std::string& testbed_yaml);

/// Makes `name` the active object. @throws InvalidArgument listing the names.
void SelectObject(SimModel& model, const std::string& name);
/// How far above the centres of a tripod's seat balls a ball of radius
/// `radius_m` rests on them: √((r + r_seat)² − r_circle²) [m]. @throws
/// InvalidArgument when it would fall through (r + r_seat ≤ r_circle).
double TripodSeatLift(const SupportModel& tripod, double radius_m);

/// Gives the active object another size — a sphere's radius, or a box's half
/// extents — and re-seats it on its support, which stays where the file put
/// it (built for the object as configured): a ball on the tripod's seats at
/// the height its radius gives, a box on the pedestal's top. The controller
/// is not told (docs/sim.md "Objects of another size"). @throws
/// InvalidArgument for a non-positive size, the wrong shape, or a ball that
/// would fall through the seats.
void ResizeObject(SimModel& model, double radius_m);
void ResizeObject(SimModel& model, const Vector3& half_extents_m);

/// Makes `name` the active pad profile. @throws InvalidArgument listing the names.
void SelectPadProfile(SimModel& model, const std::string& name);
/// Makes `name` the active finger type. @throws InvalidArgument listing them.
void SelectFingerType(SimModel& model, const std::string& name);

}  // namespace tactus::sim
