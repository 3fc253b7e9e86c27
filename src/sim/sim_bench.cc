#include "tactus/sim/sim_bench.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "arm_model.h"
#include "link_collisions.h"
#include "ode_support.h"
#include "tactus/core/error.h"
#include "tactus/kinematics/forward_kinematics.h"

namespace tactus::sim {
namespace {

using internal::ArmFrames;
using internal::ArmInertia;
using internal::FromOde;
using internal::MakeSurface;
using internal::PairSurface;
using internal::Series;
using internal::ToOde;
using internal::ToVector;

constexpr int kMaxContacts = 64;

enum class GeomKind : unsigned char { kTip, kObject, kStatic };
constexpr unsigned long kTipBit = 1;
constexpr unsigned long kObjectBit = 2;
constexpr unsigned long kStaticBit = 4;

struct GeomTag {
  GeomKind kind = GeomKind::kStatic;
  int finger = -1;  // tips: the arm; statics: the index into static_tags
  double mu = 0.0;  // static surfaces only
};

enum class PairKind : unsigned char { kTipObject, kTipStatic, kObjectStatic };

struct ContactRecord {
  PairKind kind = PairKind::kTipObject;
  int finger = -1;
  dBodyID body1 = nullptr;
  dBodyID body2 = nullptr;
  Vector3 c1 = Vector3::Zero();  // body centres before the step
  Vector3 c2 = Vector3::Zero();
  Vector3 pos = Vector3::Zero();
  Vector3 normal = Vector3::Zero();  // ODE's: moving g1 along it separates
};

// An object's orientation as it rests on its support: turned about palm z.
Matrix3 RestingRotation(const ObjectModel& o) {
  return Eigen::AngleAxisd(o.yaw_rad, Vector3::UnitZ()).toRotationMatrix();
}

// Ad_Xᵀ: a wrench in P coordinates (about P's origin) to S coordinates
// (about S's origin), X = X_PS (MLS eq. 2.66).
Wrench WrenchInStation(const Pose& X_PS, const Wrench& W_P) {
  const Matrix3 Rt = X_PS.linear().transpose();
  const Vector3 f = W_P.head<3>();
  Wrench W_S;
  W_S.head<3>().noalias() = Rt * f;
  W_S.tail<3>().noalias() = Rt * (W_P.tail<3>() - X_PS.translation().cross(f));
  return W_S;
}

struct ArmSim {
  // Configuration and motion, motors at joint scale (m), joints θ = C m.
  JointVector m = JointVector::Zero();
  JointVector m_dot = JointVector::Zero();
  JointVector q = JointVector::Zero();
  JointVector q_dot = JointVector::Zero();
  std::array<ServoAxis, kJointsPerArm> servo{};
  std::array<double, kJointsPerArm> volts{};
  ArmFrames frames;                  // at q
  Pose X_PF_arm = Pose::Identity();  // tip-ball centre where the arm holds it (FK), axes of f
  Pose X_PF = Pose::Identity();      // the tip ball as ODE has it (pads use this)
  dBodyID tip_body = nullptr;        // reduced: dynamic ball; full: link 6
  dGeomID tip_geom = nullptr;
  // Reduced mode: kinematic mount on the arm, soft fixed joint to the tip.
  dBodyID mount_body = nullptr;
  dJointID mount_joint = nullptr;
  dJointFeedback mount_feedback{};
  Vector3 tip_centre_before = Vector3::Zero();
  Wrench W_mount_P = Wrench::Zero();  // the finger's wrench on the arm, last sample
  std::array<dBodyID, kJointsPerArm> links{};  // full: link bodies
  std::array<dJointID, kJointsPerArm> hinges{};
  std::array<double, kJointsPerArm> hinge_angle{};  // unwrapped
};

}  // namespace

struct SimBench::Impl {
  SimModel model;
  internal::OdeLibrary ode_library;
  internal::OdeMessageLog messages;
  internal::WorldPtr world;
  internal::SpacePtr space;
  internal::JointGroupPtr contact_group;
  std::thread::id ode_thread;

  ArmInertia inertia;
  Matrix6 C = Matrix6::Identity();        // θ = C m
  Matrix6 C_inv_T = Matrix6::Identity();  // τ_θ = C⁻ᵀ τ_m
  std::array<ArmSim, kNumArms> arms{};
  std::array<GeomTag, kNumArms> tip_tags{};
  GeomTag object_tag{GeomKind::kObject, -1, 0.0};
  // Static surfaces: [0] the support, [1] the platform, [2 + i] fixture i.
  // Sized once at construction (geoms point into it).
  std::vector<GeomTag> static_tags;
  // The arm links' collisions (null without), and what they may touch.
  std::unique_ptr<internal::LinkCollisions> links;
  internal::LinkTargets link_targets;
  dBodyID object_body = nullptr;
  dGeomID object_geom = nullptr;
  ObjectGeometry object_geometry;  // at the last collision

  PairSurface tip_object;
  std::vector<PairSurface> tip_static;
  std::vector<PairSurface> object_static;

  std::array<dContact, 8> collide_buffer{};
  std::array<ContactRecord, kMaxContacts> records{};
  std::array<dJointFeedback, kMaxContacts> feedback{};
  int record_count = 0;
  int dropped = 0;

  PadPatch patch;
  NoiseSource noise;
  unsigned long ode_seed = 0;
  std::array<PadForces, kNumArms> pad_forces{};
  PadTruth pad_truth;  // the pad profile's sensor (docs/sim.md "Pad truth profiles")
  std::array<std::array<std::int16_t, kPadsPerFinger>, kNumArms> pad_codes{};
  GroundTruth truth;
  std::uint64_t samples = 0;
  double h = 1e-3;  // ODE step

  Impl(const SimModel& m, std::uint64_t seed);
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  void BuildStatic();
  void BuildObject();
  void BuildArms();
  void BuildLinkCollisions(const std::vector<double>& static_mu);
  void PlaceArm(int a);
  std::int32_t Encoder(int a, int j) const;
  void IntegrateReduced(ArmSim& arm, double dt);
  void ApplyFullTorques(ArmSim& arm);
  void ReadFullJoints(ArmSim& arm);
  void SetKinematicTip(ArmSim& arm);
  void Collide();
  void OnNear(dGeomID g1, dGeomID g2) noexcept;
  void ReadContacts(double weight);
  void UpdatePads();
  void Step();
  static void NearCallback(void* data, dGeomID g1, dGeomID g2) {
    static_cast<Impl*>(data)->OnNear(g1, g2);
  }
};

SimBench::Impl::Impl(const SimModel& m, std::uint64_t seed) : model(m), noise(seed) {
  if (model.physics_substeps < 1) throw InvalidArgument("physics_substeps must be >= 1");
  if (!(model.sample_time_s > 0.0)) throw InvalidArgument("sample_time_s must be positive");
  for (int i = 1; i < kNumArms; ++i)
    if (model.bench.tip_radius_m[static_cast<std::size_t>(i)] != model.bench.tip_radius_m[0])
      throw InvalidArgument("the pad model needs the four tip radii equal");
  {
    std::uint64_t x = seed ^ 0x5DEECE66DULL;
    x = (x ^ (x >> 33)) * 0xFF51AFD7ED558CCDULL;
    ode_seed = static_cast<unsigned long>(x ^ (x >> 33));
  }
  h = model.sample_time_s / model.physics_substeps;
  internal::ScopedOdeMessageLog scope(&messages);
  ode_thread = std::this_thread::get_id();
  world.reset(dWorldCreate());
  space.reset(dSimpleSpaceCreate(nullptr));
  contact_group.reset(dJointGroupCreate(0));
  dWorldSetGravity(world.get(), model.gravity_P.x(), model.gravity_P.y(), model.gravity_P.z());
  dWorldSetERP(world.get(), model.ode.erp);
  dWorldSetCFM(world.get(), model.ode.cfm);
  dWorldSetQuickStepNumIterations(world.get(), model.dynamics == ArmDynamics::kFull
                                                   ? model.ode.full_quick_iterations
                                                   : model.ode.quick_iterations);
  dWorldSetContactSurfaceLayer(world.get(), model.ode.contact_surface_layer_m);
  dWorldSetAutoDisableFlag(world.get(), 0);

  const auto& drive = model.bench.drive[0];
  C = drive.coupling.JointFromMotor();
  C_inv_T = drive.coupling.MotorFromJoint().transpose();
  inertia = internal::BuildArmInertia(model, model.bench.tip_radius_m[0]);
  patch = PadPatch(model.pads, model.bench.tip_radius_m[0]);

  const SurfaceMaterial& f = model.finger;
  const SurfaceMaterial& o = model.object.material;
  const SupportModel& support = model.Support(model.object.support);
  std::vector<double> static_mu{support.material.mu, model.platform_mu};
  for (const FixtureModel& fx : model.fixtures) static_mu.push_back(fx.mu);
  tip_static.resize(static_mu.size());
  object_static.resize(static_mu.size());
  static_tags.resize(static_mu.size());
  tip_object = MakeSurface(Series(f.stiffness_n_m, o.stiffness_n_m),
                           Series(f.damping_n_s_m, o.damping_n_s_m), std::sqrt(f.mu * o.mu),
                           f.spin_friction_m, f.rolling_friction_m, h);
  for (std::size_t s = 0; s < static_mu.size(); ++s) {
    tip_static[s] = MakeSurface(f.stiffness_n_m, f.damping_n_s_m, std::sqrt(f.mu * static_mu[s]),
                                f.spin_friction_m, 0.0, h);
    object_static[s] = MakeSurface(o.stiffness_n_m, o.damping_n_s_m, std::sqrt(o.mu * static_mu[s]),
                                   0.0, o.rolling_friction_m, h);
    static_tags[s] = GeomTag{GeomKind::kStatic, static_cast<int>(s), static_mu[s]};
  }

  BuildStatic();
  BuildObject();
  BuildArms();
  if (model.link_collisions) BuildLinkCollisions(static_mu);
  pad_truth = PadTruth(model.pad_truth, model.pads, model.sample_time_s, seed);
}

void SimBench::Impl::BuildStatic() {
  dGeomID plane = dCreatePlane(space.get(), 0.0, 0.0, 1.0, 0.0);
  dGeomSetData(plane, &static_tags[1]);
  dGeomSetCategoryBits(plane, kStaticBit);
  dGeomSetCollideBits(plane, kTipBit | kObjectBit);
  link_targets.statics.push_back({plane, 0.0, true, 1});

  const ObjectModel& o = model.object;
  const SupportModel& s = model.Support(o.support);
  const Vector3 c = o.p_PoOo_P;
  const auto add_static = [&](dGeomID g) {
    dGeomSetData(g, &static_tags[0]);
    dGeomSetCategoryBits(g, kStaticBit);
    dGeomSetCollideBits(g, kTipBit | kObjectBit);
    link_targets.statics.push_back({g, internal::BoundingRadius(g), false, 0});
  };
  if (s.kind == SupportKind::kTripod) {
    if (o.shape != ObjectShape::kSphere)
      throw InvalidArgument("the tripod support holds spheres only");
    const double z_seat = c.z() - TripodSeatLift(s, o.radius_m);
    for (int k = 0; k < 3; ++k) {
      const double a = std::numbers::pi / 2.0 + 2.0 * std::numbers::pi * k / 3.0;
      dGeomID seat = dCreateSphere(space.get(), s.seat_radius_m);
      dGeomSetPosition(seat, c.x() + s.seat_circle_radius_m * std::cos(a),
                       c.y() + s.seat_circle_radius_m * std::sin(a), z_seat);
      add_static(seat);
    }
    // The post stops 1 cm under the ball, so only the seats carry it.
    const double top = std::min(z_seat, c.z() - o.radius_m) - 0.01;
    if (top > 0.0) {
      dGeomID post =
          dCreateBox(space.get(), 2.0 * s.post_half_width_m, 2.0 * s.post_half_width_m, top);
      dGeomSetPosition(post, c.x(), c.y(), 0.5 * top);
      add_static(post);
    }
  } else {
    const double bottom =
        c.z() - (o.shape == ObjectShape::kBox ? o.half_extents_m.z() : o.radius_m);
    if (!(bottom > 0.0))
      throw InvalidArgument("the object's resting centre puts it below the platform");
    dGeomID top = dCreateBox(space.get(), 2.0 * s.half_width_m, 2.0 * s.half_width_m, bottom);
    dGeomSetPosition(top, c.x(), c.y(), 0.5 * bottom);
    add_static(top);
  }
  for (std::size_t i = 0; i < model.fixtures.size(); ++i) {
    const FixtureModel& f = model.fixtures[i];
    const Vector3 w = 2.0 * f.half_extents_m;
    dGeomID box = dCreateBox(space.get(), w.x(), w.y(), w.z());
    dGeomSetPosition(box, f.p_PoBo_P.x(), f.p_PoBo_P.y(), f.p_PoBo_P.z());
    add_static(box);
    dGeomSetData(box, &static_tags[2 + i]);
    link_targets.statics.back().index = static_cast<int>(2 + i);
  }
}

void SimBench::Impl::BuildObject() {
  const ObjectModel& o = model.object;
  object_body = dBodyCreate(world.get());
  dMass mass;
  if (o.shape == ObjectShape::kSphere) {
    dMassSetSphereTotal(&mass, o.mass_kg, o.radius_m);
    object_geom = dCreateSphere(space.get(), o.radius_m);
  } else {
    const Vector3 w = 2.0 * o.half_extents_m;
    dMassSetBoxTotal(&mass, o.mass_kg, w.x(), w.y(), w.z());
    object_geom = dCreateBox(space.get(), w.x(), w.y(), w.z());
  }
  dBodySetMass(object_body, &mass);
  dGeomSetBody(object_geom, object_body);
  dGeomSetData(object_geom, &object_tag);
  dGeomSetCategoryBits(object_geom, kObjectBit);
  dGeomSetCollideBits(object_geom, kTipBit | kStaticBit);
  link_targets.object = object_geom;
  link_targets.object_radius = internal::BoundingRadius(object_geom);
  object_geometry.shape = o.shape;
  object_geometry.radius_m = o.radius_m;
  object_geometry.half_extents_m = o.half_extents_m;
  dBodySetPosition(object_body, o.p_PoOo_P.x(), o.p_PoOo_P.y(), o.p_PoOo_P.z());
  dMatrix3 R;
  ToOde(RestingRotation(o), R);
  dBodySetRotation(object_body, R);
}

void SimBench::Impl::BuildArms() {
  const kinematics::Puma560Model& arm_model = model.bench.model;
  const double r_f = model.bench.tip_radius_m[0];
  for (int a = 0; a < kNumArms; ++a) {
    ArmSim& arm = arms[static_cast<std::size_t>(a)];
    const Pose& X_PS = model.bench.X_PS[static_cast<std::size_t>(a)];
    tip_tags[static_cast<std::size_t>(a)] = GeomTag{GeomKind::kTip, a, 0.0};
    arm.tip_geom = dCreateSphere(space.get(), r_f);
    dGeomSetData(arm.tip_geom, &tip_tags[static_cast<std::size_t>(a)]);
    dGeomSetCategoryBits(arm.tip_geom, kTipBit);
    dGeomSetCollideBits(arm.tip_geom, kObjectBit | kStaticBit);
    link_targets.tips[static_cast<std::size_t>(a)] = arm.tip_geom;
    for (int j = 0; j < kJointsPerArm; ++j)
      arm.servo[static_cast<std::size_t>(j)] = ServoAxis(model.servo[static_cast<std::size_t>(j)]);

    if (model.dynamics == ArmDynamics::kReduced) {
      // The tip ball is dynamic (its assembly mass, gravity off: the arm
      // model already carries its weight) on a spring–damper to a kinematic
      // mount that the arm's FK places; the mount joint's force is what the
      // arm feels (Jᵀ at the next sample).
      arm.mount_body = dBodyCreate(world.get());
      dBodySetKinematic(arm.mount_body);
      arm.tip_body = dBodyCreate(world.get());
      dMass mass;
      dMassSetSphereTotal(&mass, model.finger_assembly_mass_kg, r_f);
      dBodySetMass(arm.tip_body, &mass);
      dBodySetGravityMode(arm.tip_body, 0);
      dGeomSetBody(arm.tip_geom, arm.tip_body);
      arm.mount_joint = dJointCreateFixed(world.get(), nullptr);
      dJointAttach(arm.mount_joint, arm.tip_body, arm.mount_body);
      dJointSetFixed(arm.mount_joint);  // both at the origin now: zero offset
      const PairSurface mount = MakeSurface(model.finger_mount_stiffness_n_m,
                                            model.finger_mount_damping_n_s_m, 0.0, 0.0, 0.0, h);
      dJointSetFixedParam(arm.mount_joint, dParamERP, mount.erp);
      dJointSetFixedParam(arm.mount_joint, dParamCFM, mount.cfm);
      dJointSetFeedback(arm.mount_joint, &arm.mount_feedback);
      continue;
    }
    // Full dynamics: links at θ = 0 with body axes = station axes, hinges
    // set there (ODE takes the attach pose as angle 0), then moved to θ0.
    const Matrix3& R_PS = X_PS.linear();
    for (int j = 0; j < kJointsPerArm; ++j) {
      const auto k = static_cast<std::size_t>(j);
      dBodyID b = dBodyCreate(world.get());
      const Matrix3 I = inertia.inertia0_S[k] + inertia.rotor_inertia[k] * arm_model.joint(j).w_S *
                                                    arm_model.joint(j).w_S.transpose();
      dMass mass;
      dMassSetParameters(&mass, inertia.mass_kg[k], 0.0, 0.0, 0.0, I(0, 0), I(1, 1), I(2, 2),
                         I(0, 1), I(0, 2), I(1, 2));
      dBodySetMass(b, &mass);
      const Vector3 c = X_PS * inertia.com0_S[k];
      dBodySetPosition(b, c.x(), c.y(), c.z());
      dMatrix3 R;
      ToOde(R_PS, R);
      dBodySetRotation(b, R);
      arm.links[k] = b;
    }
    for (int j = 0; j < kJointsPerArm; ++j) {
      const auto k = static_cast<std::size_t>(j);
      dJointID hinge = dJointCreateHinge(world.get(), nullptr);
      dJointAttach(hinge, arm.links[k], j == 0 ? nullptr : arm.links[k - 1]);
      const Vector3 anchor = X_PS * arm_model.joint(j).q_S;
      const Vector3 axis = R_PS * arm_model.joint(j).w_S;
      dJointSetHingeAnchor(hinge, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(hinge, axis.x(), axis.y(), axis.z());
      // Coulomb friction as ODE's velocity motor with target 0 and the
      // friction torque as its force limit: implicit, so it sticks cleanly.
      dJointSetHingeParam(hinge, dParamVel, 0.0);
      dJointSetHingeParam(hinge, dParamFMax, inertia.coulomb[k]);
      arm.hinges[k] = hinge;
    }
    arm.tip_body = arm.links[5];
    dGeomSetBody(arm.tip_geom, arm.links[5]);
    const Vector3 p_F0 = arm_model.X_Sf_zero() * Vector3(-r_f, 0.0, 0.0);
    const Vector3 offset = p_F0 - inertia.com0_S[5];  // body axes = station axes at θ = 0
    dGeomSetOffsetPosition(arm.tip_geom, offset.x(), offset.y(), offset.z());
  }
  std::array<JointVector, kNumArms> q0 = model.initial_joints;
  for (int a = 0; a < kNumArms; ++a) {
    ArmSim& arm = arms[static_cast<std::size_t>(a)];
    arm.q = q0[static_cast<std::size_t>(a)];
    arm.m = kinematics::MotorsFromJoints(model.bench.drive[static_cast<std::size_t>(a)].coupling,
                                         arm.q);
    PlaceArm(a);
  }
}

// The arm links' collisions (link_collisions.h), each arm's links placed.
void SimBench::Impl::BuildLinkCollisions(const std::vector<double>& static_mu) {
  link_targets.tip_radius = model.bench.tip_radius_m[0];
  std::array<std::array<dBodyID, kJointsPerArm>, kNumArms> full_links{};
  for (std::size_t a = 0; a < kNumArms; ++a) full_links[a] = arms[a].links;
  links = std::make_unique<internal::LinkCollisions>(model, inertia, world.get(), full_links,
                                                     static_mu, h);
  for (int a = 0; a < kNumArms; ++a)
    links->Place(a, arms[static_cast<std::size_t>(a)].frames, arms[static_cast<std::size_t>(a)].q_dot);
}

// Puts arm a at rest at arm.q (set by the caller) and its servos on there.
void SimBench::Impl::PlaceArm(int a) {
  ArmSim& arm = arms[static_cast<std::size_t>(a)];
  const Pose& X_PS = model.bench.X_PS[static_cast<std::size_t>(a)];
  arm.m_dot.setZero();
  arm.q_dot.setZero();
  arm.W_mount_P.setZero();
  internal::ComputeArmFrames(model.bench.model, inertia, arm.q, &arm.frames);
  const double r_f = model.bench.tip_radius_m[0];
  arm.X_PF_arm = X_PS * arm.frames.X_Sf * Eigen::Translation3d(-r_f, 0.0, 0.0);
  arm.X_PF = arm.X_PF_arm;
  if (model.dynamics == ArmDynamics::kReduced) {
    SetKinematicTip(arm);
    if (links) links->Place(a, arm.frames, arm.q_dot);
    const Vector3 c = arm.X_PF.translation();
    dBodySetPosition(arm.tip_body, c.x(), c.y(), c.z());
    dMatrix3 R;
    ToOde(arm.X_PF.linear(), R);
    dBodySetRotation(arm.tip_body, R);
    dBodySetLinearVel(arm.tip_body, 0.0, 0.0, 0.0);
    dBodySetAngularVel(arm.tip_body, 0.0, 0.0, 0.0);
  } else {
    for (std::size_t k = 0; k < kJointsPerArm; ++k) {
      const Vector3 c = X_PS * arm.frames.com_S[k];
      dBodySetPosition(arm.links[k], c.x(), c.y(), c.z());
      dMatrix3 R;
      ToOde(X_PS.linear() * arm.frames.R_S[k], R);
      dBodySetRotation(arm.links[k], R);
      dBodySetLinearVel(arm.links[k], 0.0, 0.0, 0.0);
      dBodySetAngularVel(arm.links[k], 0.0, 0.0, 0.0);
      arm.hinge_angle[k] = arm.q[static_cast<Eigen::Index>(k)];
    }
  }
  for (int j = 0; j < kJointsPerArm; ++j)
    arm.servo[static_cast<std::size_t>(j)].ResetAt(Encoder(a, j));
}

std::int32_t SimBench::Impl::Encoder(int a, int j) const {
  const ArmSim& arm = arms[static_cast<std::size_t>(a)];
  const auto& e = model.bench.drive[static_cast<std::size_t>(a)].encoders;
  const auto k = static_cast<std::size_t>(j);
  const double counts = e.sign[k] * e.counts_per_rad[k] * arm.m[j] + e.zero_counts[k];
  return static_cast<std::int32_t>(std::floor(counts));
}

void SimBench::Impl::IntegrateReduced(ArmSim& arm, double dt) {
  const std::size_t a = static_cast<std::size_t>(&arm - arms.data());
  const Pose& X_PS = model.bench.X_PS[a];
  const auto& enc = model.bench.drive[a].encoders;
  const ArmFrames& f = arm.frames;
  const Vector3 g_S = X_PS.linear().transpose() * model.gravity_P;
  const JointVector tau_gravity = internal::GravityTorques(inertia, f, g_S);
  const Wrench W_S = WrenchInStation(X_PS, arm.W_mount_P);
  const JointVector tau_contact = f.J_spatial.transpose() * W_S;
  const JointVector tau_ext_m = C.transpose() * (tau_gravity + tau_contact);
  const JointVector link_diag = internal::LinkInertiaDiagonal(inertia, f);
  for (int i = 0; i < kJointsPerArm; ++i) {
    const auto k = static_cast<std::size_t>(i);
    double M = inertia.rotor_inertia[k];
    for (int r = 0; r < kJointsPerArm; ++r) M += C(r, i) * C(r, i) * link_diag[r];
    const double tau_motor = arm.volts[k] * inertia.torque_per_volt[k] * enc.sign[k];
    // Semi-implicit Euler: viscous friction implicit, Coulomb friction as a
    // bounded impulse that can stop the motor but never reverse it.
    const double denom = M + dt * inertia.viscous[k];
    const double v_free = (M * arm.m_dot[i] + dt * (tau_motor + tau_ext_m[i])) / denom;
    const double v_stick = dt * inertia.coulomb[k] / denom;
    const double v = std::abs(v_free) <= v_stick ? 0.0 : v_free - std::copysign(v_stick, v_free);
    arm.m_dot[i] = v;
    arm.m[i] += dt * v;
  }
  arm.q.noalias() = C * arm.m;
  arm.q_dot.noalias() = C * arm.m_dot;
}

// Reduced mode: the mount sits at the pose of the current frames and moves
// with the joint velocities just integrated, so ODE's step carries it to the
// next pose and the mount spring sees its true velocity.
void SimBench::Impl::SetKinematicTip(ArmSim& arm) {
  const std::size_t a = static_cast<std::size_t>(&arm - arms.data());
  const Pose& X_PS = model.bench.X_PS[a];
  const Vector3 c = arm.X_PF_arm.translation();
  dBodySetPosition(arm.mount_body, c.x(), c.y(), c.z());
  dMatrix3 R;
  ToOde(arm.X_PF_arm.linear(), R);
  dBodySetRotation(arm.mount_body, R);
  const Twist V_S = arm.frames.J_spatial * arm.q_dot;
  const Vector3 p_F_S = X_PS.inverse() * c;
  const Vector3 v_P = X_PS.linear() * (V_S.head<3>() + V_S.tail<3>().cross(p_F_S));
  const Vector3 w_P = X_PS.linear() * V_S.tail<3>();
  dBodySetLinearVel(arm.mount_body, v_P.x(), v_P.y(), v_P.z());
  dBodySetAngularVel(arm.mount_body, w_P.x(), w_P.y(), w_P.z());
}

void SimBench::Impl::ApplyFullTorques(ArmSim& arm) {
  const std::size_t a = static_cast<std::size_t>(&arm - arms.data());
  const auto& enc = model.bench.drive[a].encoders;
  JointVector tau_m;
  for (int i = 0; i < kJointsPerArm; ++i) {
    const auto k = static_cast<std::size_t>(i);
    tau_m[i] =
        arm.volts[k] * inertia.torque_per_volt[k] * enc.sign[k] - inertia.viscous[k] * arm.m_dot[i];
  }
  const JointVector tau_q = C_inv_T * tau_m;
  for (std::size_t k = 0; k < kJointsPerArm; ++k)
    dJointAddHingeTorque(arm.hinges[k], tau_q[static_cast<Eigen::Index>(k)]);
}

void SimBench::Impl::ReadFullJoints(ArmSim& arm) {
  const std::size_t a = static_cast<std::size_t>(&arm - arms.data());
  for (std::size_t k = 0; k < kJointsPerArm; ++k) {
    const double raw = dJointGetHingeAngle(arm.hinges[k]);
    arm.hinge_angle[k] += std::remainder(raw - arm.hinge_angle[k], 2.0 * std::numbers::pi);
    arm.q[static_cast<Eigen::Index>(k)] = arm.hinge_angle[k];
    arm.q_dot[static_cast<Eigen::Index>(k)] = dJointGetHingeAngleRate(arm.hinges[k]);
  }
  const auto& coupling = model.bench.drive[a].coupling;
  arm.m = kinematics::MotorsFromJoints(coupling, arm.q);
  arm.m_dot = kinematics::MotorsFromJoints(coupling, arm.q_dot);
  internal::ComputeArmFrames(model.bench.model, inertia, arm.q, &arm.frames);
}

void SimBench::Impl::Collide() {
  record_count = 0;
  for (ArmSim& arm : arms) {
    // The tip ball as ODE has it when colliding (pads are computed there).
    arm.X_PF.linear() = FromOde(dGeomGetRotation(arm.tip_geom));
    arm.X_PF.translation() = ToVector(dGeomGetPosition(arm.tip_geom));
    arm.tip_centre_before = ToVector(dBodyGetPosition(arm.tip_body));
  }
  object_geometry.X_PO.linear() = FromOde(dBodyGetRotation(object_body));
  object_geometry.X_PO.translation() = ToVector(dBodyGetPosition(object_body));
  dSpaceCollide(space.get(), this, &NearCallback);
  if (links) links->Collide(link_targets, contact_group.get(), &truth);
}

void SimBench::Impl::OnNear(dGeomID g1, dGeomID g2) noexcept {
  const auto* t1 = static_cast<const GeomTag*>(dGeomGetData(g1));
  const auto* t2 = static_cast<const GeomTag*>(dGeomGetData(g2));
  if (t1 == nullptr || t2 == nullptr) return;
  // Order the pair: tip first, else object first.
  if (t2->kind == GeomKind::kTip ||
      (t2->kind == GeomKind::kObject && t1->kind == GeomKind::kStatic)) {
    std::swap(g1, g2);
    std::swap(t1, t2);
  }
  PairKind kind;
  const PairSurface* surface = nullptr;
  if (t1->kind == GeomKind::kTip && t2->kind == GeomKind::kObject) {
    kind = PairKind::kTipObject;
    surface = &tip_object;
  } else if (t1->kind == GeomKind::kTip && t2->kind == GeomKind::kStatic) {
    kind = PairKind::kTipStatic;
    surface = &tip_static[static_cast<std::size_t>(t2->finger)];
  } else if (t1->kind == GeomKind::kObject && t2->kind == GeomKind::kStatic) {
    kind = PairKind::kObjectStatic;
    surface = &object_static[static_cast<std::size_t>(t2->finger)];
  } else {
    return;
  }
  const int max_n =
      std::min(model.ode.max_contacts_per_pair, static_cast<int>(collide_buffer.size()));
  const int n = dCollide(g1, g2, max_n, &collide_buffer[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    dContact& c = collide_buffer[static_cast<std::size_t>(i)];
    const Vector3 normal = ToVector(c.geom.normal);  // moving g1 along it separates
    const Vector3 pos = ToVector(c.geom.pos);
    if (record_count >= kMaxContacts) {
      ++dropped;
      continue;
    }
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    c.surface.mu = surface->mu;
    c.surface.soft_erp = surface->erp;
    c.surface.soft_cfm = surface->cfm;
    if (surface->spin > 0.0 || surface->rolling > 0.0) {
      c.surface.mode |= dContactRolling;
      c.surface.rho = surface->rolling;
      c.surface.rho2 = surface->rolling;
      c.surface.rhoN = surface->spin;
    }
    dBodyID b1 = dGeomGetBody(g1);
    dBodyID b2 = dGeomGetBody(g2);
    dJointID j = dJointCreateContact(world.get(), contact_group.get(), &c);
    dJointAttach(j, b1, b2);
    const auto idx = static_cast<std::size_t>(record_count++);
    dJointSetFeedback(j, &feedback[idx]);
    ContactRecord& r = records[idx];
    r.kind = kind;
    r.finger = t1->kind == GeomKind::kTip ? t1->finger : -1;
    r.body1 = b1;
    r.body2 = b2;
    r.c1 = b1 ? ToVector(dBodyGetPosition(b1)) : Vector3::Zero();
    r.c2 = b2 ? ToVector(dBodyGetPosition(b2)) : Vector3::Zero();
    r.pos = pos;
    r.normal = normal;
  }
}

// Contact forces of the step just taken → tip wrenches and ground truth.
// `weight` averages over physics substeps.
void SimBench::Impl::ReadContacts(double weight) {
  for (int i = 0; i < record_count; ++i) {
    const ContactRecord& r = records[static_cast<std::size_t>(i)];
    const dJointFeedback& fb = feedback[static_cast<std::size_t>(i)];
    const Vector3 f1 = ToVector(fb.f1);
    const Vector3 t1 = ToVector(fb.t1);
    const Vector3 f2 = ToVector(fb.f2);
    const Vector3 t2 = ToVector(fb.t2);
    if (r.kind == PairKind::kObjectStatic) {
      ++truth.support_contacts;
      truth.support_normal_force_n += weight * f1.dot(r.normal);
      continue;
    }
    FingerContactTruth& ft = truth.fingers[static_cast<std::size_t>(r.finger)];
    Wrench W = Wrench::Zero();
    if (r.kind == PairKind::kTipObject) {
      // From the object's side (always dynamic): the tip gets the opposite.
      W.head<3>() = -f2;
      W.tail<3>() = -(r.c2.cross(f2) + t2);
      // The point: the contact pressing hardest, else (none presses: a
      // contact ODE found as the tip leaves) the first one found, so a
      // touching finger always has a point on the object.
      const bool first = !ft.touching_object;
      ft.touching_object = true;
      const double fn = W.head<3>().dot(r.normal);
      if (first) ft.p_contact_P = r.pos;
      if (fn > 0.0) {
        if (fn > ft.normal_force_n) ft.p_contact_P = r.pos;
        ft.normal_force_n += weight * fn;
      }
    } else {  // tip–static: the tip's own side (dynamic in both modes)
      W.head<3>() = f1;
      W.tail<3>() = r.c1.cross(f1) + t1;
      ft.touching_static = true;
    }
    ft.W_tip_P += weight * W;
  }
  if (model.dynamics != ArmDynamics::kReduced) return;
  for (ArmSim& arm : arms) {
    // The mount joint pulls the tip with (f1, t1 about the tip's centre);
    // the arm gets the opposite.
    const Vector3 f1 = ToVector(arm.mount_feedback.f1);
    const Vector3 t1 = ToVector(arm.mount_feedback.t1);
    arm.W_mount_P.head<3>() -= weight * f1;
    arm.W_mount_P.tail<3>() -= weight * (arm.tip_centre_before.cross(f1) + t1);
  }
}

void SimBench::Impl::UpdatePads() {
  const PadModel& pads = model.pads;
  for (std::size_t a = 0; a < kNumArms; ++a) {
    FingerContactTruth& ft = truth.fingers[a];
    // Hertz-scaled patch depth, matched to ODE's linear law at F_ref.
    const double f_ref = pads.patch_reference_force_n;
    const double depth =
        f_ref / tip_object.stiffness * std::cbrt(std::pow(ft.normal_force_n / f_ref, 2.0));
    pad_forces[a] = ft.normal_force_n > 0.0 ? patch.Split(arms[a].X_PF, object_geometry,
                                                          ft.p_contact_P, ft.normal_force_n, depth)
                                            : PadForces{};
    ft.pad_forces_n = pad_forces[a];
    for (std::size_t k = 0; k < kPadsPerFinger; ++k) {
      // The same number of draws every sample, contact or not: determinism
      // does not depend on when contacts happen.
      const double v = pad_truth.Volts(static_cast<int>(a), static_cast<int>(k), pad_forces[a]) +
                       pads.noise_sigma_v * noise.Gaussian();
      pad_codes[a][k] = AdcCode(pads, v);
    }
  }
}

void SimBench::Impl::Step() {
  internal::ScopedOdeMessageLog scope(&messages);
  if (std::this_thread::get_id() != ode_thread) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    ode_thread = std::this_thread::get_id();
  }
  const double dt = model.sample_time_s;
  for (int a = 0; a < kNumArms; ++a) {
    ArmSim& arm = arms[static_cast<std::size_t>(a)];
    for (int j = 0; j < kJointsPerArm; ++j)
      arm.volts[static_cast<std::size_t>(j)] =
          arm.servo[static_cast<std::size_t>(j)].Update(Encoder(a, j));
  }
  const bool reduced = model.dynamics == ArmDynamics::kReduced;
  for (ArmSim& arm : arms) {
    if (reduced) {
      IntegrateReduced(arm, dt);
      SetKinematicTip(arm);  // at the old pose, moving at the new velocity
      if (links) links->Place(static_cast<int>(&arm - arms.data()), arm.frames, arm.q_dot);
    }
    arm.W_mount_P.setZero();
  }
  truth.fingers = {};
  truth.support_contacts = 0;
  truth.support_normal_force_n = 0.0;
  truth.link_contact_count = 0;
  const double weight = 1.0 / model.physics_substeps;
  for (int s = 0; s < model.physics_substeps; ++s) {
    if (!reduced)
      for (ArmSim& arm : arms) ApplyFullTorques(arm);
    Collide();
    dRandSetSeed(ode_seed);
    if (model.ode.stepper == OdeStepper::kExact)
      dWorldStep(world.get(), h);
    else
      dWorldQuickStep(world.get(), h);
    ode_seed = dRandGetSeed();
    ReadContacts(weight);
    dJointGroupEmpty(contact_group.get());
    if (!reduced)
      for (ArmSim& arm : arms) ReadFullJoints(arm);
  }
  if (reduced) {
    const double r_f = model.bench.tip_radius_m[0];
    for (std::size_t a = 0; a < kNumArms; ++a) {
      ArmSim& arm = arms[a];
      internal::ComputeArmFrames(model.bench.model, inertia, arm.q, &arm.frames);
      arm.X_PF_arm = model.bench.X_PS[a] * arm.frames.X_Sf * Eigen::Translation3d(-r_f, 0.0, 0.0);
    }
  }
  UpdatePads();  // at the poses the contacts were found
  for (std::size_t a = 0; a < kNumArms; ++a) {
    truth.fingers[a].X_PF_ball.linear() = FromOde(dGeomGetRotation(arms[a].tip_geom));
    truth.fingers[a].X_PF_ball.translation() = ToVector(dGeomGetPosition(arms[a].tip_geom));
  }
  truth.X_PO.linear() = FromOde(dBodyGetRotation(object_body));
  truth.X_PO.translation() = ToVector(dBodyGetPosition(object_body));
  truth.V_PO.head<3>() = ToVector(dBodyGetLinearVel(object_body));
  truth.V_PO.tail<3>() = ToVector(dBodyGetAngularVel(object_body));
  ++samples;
}

// ---------------------------------------------------------------------------

std::string DescribeLinkContact(const SimModel& model, const LinkContactTruth& c) {
  const auto link_name = [&](int link) {
    return link >= 0 && static_cast<std::size_t>(link) < model.link_shapes.size()
               ? model.link_shapes[static_cast<std::size_t>(link)].name
               : std::string("link?");
  };
  std::string s = "arm " + std::to_string(c.arm + 1) + " " + link_name(c.link) + " - ";
  switch (c.with) {
    case LinkContactWith::kObject:
      return s + "object";
    case LinkContactWith::kSupport:
      return s + "support";
    case LinkContactWith::kPlatform:
      return s + "platform";
    case LinkContactWith::kFixture:
      return s + "fixture " + std::to_string(c.other + 1);
    case LinkContactWith::kLink:
      return s + "arm " + std::to_string(c.other_arm + 1) + " " + link_name(c.other);
    case LinkContactWith::kTip:
      return s + "arm " + std::to_string(c.other_arm + 1) + " tip";
  }
  return s + "?";
}

SimBench::SimBench(const SimModel& model, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(model, seed)) {
  impl_->truth.X_PO.translation() = model.object.p_PoOo_P;
  impl_->truth.X_PO.linear() = RestingRotation(model.object);
}
SimBench::~SimBench() = default;
SimBench::SimBench(SimBench&&) noexcept = default;
SimBench& SimBench::operator=(SimBench&&) noexcept = default;

const SimModel& SimBench::model() const { return impl_->model; }

ServoAxis& SimBench::axis(int board, int axis) {
  const auto& w = impl_->model.wiring.axis.at(static_cast<std::size_t>(board))
                      .at(static_cast<std::size_t>(axis));
  return motor(w.arm, w.joint);
}
const ServoAxis& SimBench::axis(int board, int axis) const {
  const auto& w = impl_->model.wiring.axis.at(static_cast<std::size_t>(board))
                      .at(static_cast<std::size_t>(axis));
  return motor(w.arm, w.joint);
}
ServoAxis& SimBench::motor(int arm, int joint) {
  return impl_->arms.at(static_cast<std::size_t>(arm)).servo.at(static_cast<std::size_t>(joint));
}
const ServoAxis& SimBench::motor(int arm, int joint) const {
  return impl_->arms.at(static_cast<std::size_t>(arm)).servo.at(static_cast<std::size_t>(joint));
}
std::int16_t SimBench::analog_code(int board, int channel) const {
  const auto& w = impl_->model.wiring.analog.at(static_cast<std::size_t>(board))
                      .at(static_cast<std::size_t>(channel));
  return impl_->pad_codes[static_cast<std::size_t>(w.finger)][static_cast<std::size_t>(w.pad)];
}
double SimBench::analog_volts(int board, int channel) const {
  return AdcVolts(impl_->model.pads, analog_code(board, channel));
}
std::uint64_t SimBench::sample_count() const { return impl_->samples; }
double SimBench::time_s() const {
  return static_cast<double>(impl_->samples) * impl_->model.sample_time_s;
}

void SimBench::StepSample() { impl_->Step(); }
void SimBench::StepSamples(int n) {
  for (int i = 0; i < n; ++i) impl_->Step();
}

void SimBench::ResetArms(const std::array<JointVector, kNumArms>& q) {
  internal::ScopedOdeMessageLog scope(&impl_->messages);
  for (int a = 0; a < kNumArms; ++a) {
    ArmSim& arm = impl_->arms[static_cast<std::size_t>(a)];
    arm.q = q[static_cast<std::size_t>(a)];
    arm.m = kinematics::MotorsFromJoints(
        impl_->model.bench.drive[static_cast<std::size_t>(a)].coupling, arm.q);
    impl_->PlaceArm(a);
  }
}

void SimBench::ResetObject() {
  internal::ScopedOdeMessageLog scope(&impl_->messages);
  const Vector3 p = impl_->model.object.p_PoOo_P;
  dBodySetPosition(impl_->object_body, p.x(), p.y(), p.z());
  dMatrix3 R;
  ToOde(RestingRotation(impl_->model.object), R);
  dBodySetRotation(impl_->object_body, R);
  dBodySetLinearVel(impl_->object_body, 0.0, 0.0, 0.0);
  dBodySetAngularVel(impl_->object_body, 0.0, 0.0, 0.0);
}

const GroundTruth& SimBench::truth() const { return impl_->truth; }
JointVector SimBench::joints(int arm) const {
  return impl_->arms.at(static_cast<std::size_t>(arm)).q;
}
JointVector SimBench::joint_velocities(int arm) const {
  return impl_->arms.at(static_cast<std::size_t>(arm)).q_dot;
}
JointVector SimBench::motor_angles(int arm) const {
  return impl_->arms.at(static_cast<std::size_t>(arm)).m;
}
Pose SimBench::X_Pf(int arm) const {
  const auto& a = impl_->arms.at(static_cast<std::size_t>(arm));
  return impl_->model.bench.X_PS[static_cast<std::size_t>(arm)] * a.frames.X_Sf;
}
int SimBench::ode_message_count() const { return impl_->messages.count; }
const char* SimBench::last_ode_message() const { return impl_->messages.last.data(); }
int SimBench::dropped_contacts() const { return impl_->dropped; }

}  // namespace tactus::sim
