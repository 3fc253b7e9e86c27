#include "tactus/planning/plan_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "plan_builder.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"

namespace tactus::planning {
namespace {

using contact::ObjectSurface;
using detail::TipRadius;
using detail::U;
using kinematics::BenchKinematics;

std::string Describe(const char* what, double value) {
  std::ostringstream s;
  s << what << ' ' << value;
  return s.str();
}

struct Capsule {
  Vector3 a, b;
  double radius;
};
constexpr int kCapsules = 6;  // column, upper arm, elbow, forearm, finger, tip ball
constexpr int kTipCapsule = 5;
constexpr std::array<const char*, kCapsules> kCapsuleNames = {
    "column", "upper arm", "elbow", "forearm", "finger", "tip ball"};

// "forearm of finger 2" (bench fingers 1-based).
std::string PartName(int capsule, int finger) {
  return std::string(kCapsuleNames[U(capsule)]) + " of finger " + std::to_string(finger + 1);
}

// Distance from point p to an axis-aligned box (0 inside).
double PointBoxDistance(const Vector3& p, const Vector3& centre, const Vector3& half) {
  return ((p - centre).cwiseAbs() - half).cwiseMax(0.0).norm();
}

// Distance from segment ab to an axis-aligned box: the point-box distance is
// convex along the segment, so a golden-section search finds its minimum.
double SegmentBoxDistance(const Vector3& a, const Vector3& b, const Vector3& centre,
                          const Vector3& half) {
  const auto f = [&](double t) { return PointBoxDistance(a + t * (b - a), centre, half); };
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 48 && hi - lo > 1e-9; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2});
}

// Closest distance between segments p1q1 and p2q2 (Ericson, Real-Time
// Collision Detection, 5.1.9).
double SegmentDistance(const Vector3& p1, const Vector3& q1, const Vector3& p2, const Vector3& q2) {
  const Vector3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-18;
  double s = 0.0, t = 0.0;
  if (a <= kEps && e <= kEps) return r.norm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// The arm's capsules in the palm frame. Points at θ = 0 in S: shoulder A on
// axes 1 and 2, elbow B on axis 3 at the upper arm's end, C = B offset by
// l3 − l1 along axis 3 (where the forearm hangs), D the wrist centre; each
// moved by the joints before it.
std::array<Capsule, kCapsules> ArmCapsules(const BenchKinematics& bench, const ArmGeometry& geo,
                                           int finger, const JointVector& q) {
  const auto& m = bench.model;
  const Pose g1 = kinematics::JointMotion(m, 0, q[0]);
  const Pose g12 = g1 * kinematics::JointMotion(m, 1, q[1]);
  const Pose g123 = g12 * kinematics::JointMotion(m, 2, q[2]);
  const Vector3 A0 = m.p_shoulder_S();
  const Vector3 D0 = m.p_wrist_S();
  const Vector3 q3 = m.joint(2).q_S, w3 = m.joint(2).w_S;
  // B0: the point of axis 3 in the plane of the shoulder normal to axis 3.
  const Vector3 B0 = q3 + w3 * w3.dot(A0 - q3);
  // C0: the point of axis 3 in the plane of the wrist normal to axis 3.
  const Vector3 C0 = q3 + w3 * w3.dot(D0 - q3);
  const Pose& X_PS = bench.X_PS[U(finger)];
  const Pose X_SF = kinematics::ForwardKinematics(m, q) * bench.X_fF(finger);
  const Vector3 S0 = X_PS * Vector3::Zero();
  const Vector3 A = X_PS * (g1 * A0), B = X_PS * (g12 * B0), C = X_PS * (g123 * C0),
                D = X_PS * (g123 * D0);
  const Vector3 F = X_PS * X_SF.translation();
  return {Capsule{S0, A, geo.column_radius_m}, Capsule{A, B, geo.upper_arm_radius_m},
          Capsule{B, C, geo.elbow_radius_m},   Capsule{C, D, geo.forearm_radius_m},
          Capsule{D, F, geo.finger_radius_m},  Capsule{F, F, TipRadius(bench, finger)}};
}

struct Clearance {
  double distance = std::numeric_limits<double>::infinity();
  int part_a = -1, part_b = -1;  // capsule indices of the closest pair
};

Clearance CapsuleClearance(const std::array<Capsule, kCapsules>& a,
                           const std::array<Capsule, kCapsules>& b) {
  Clearance best;
  for (int i = 0; i < kCapsules; ++i)
    for (int j = 0; j < kCapsules; ++j) {
      const Capsule &ca = a[U(i)], &cb = b[U(j)];
      const double d = SegmentDistance(ca.a, ca.b, cb.a, cb.b) - ca.radius - cb.radius;
      if (d < best.distance) best = {d, i, j};
    }
  return best;
}

using ArmCapsuleSet = std::array<Capsule, kCapsules>;

// Every joint of sample k of a trajectory inside its limits.
PlanCheck CheckJointLimits(const BenchKinematics& bench, const FingerTrajectory& tr, int k) {
  const JointVector& q = tr.q[U(k)];
  for (int j = 0; j < kinematics::kNumJoints; ++j) {
    const auto& jt = bench.model.joint(j);
    if (!(q[j] >= jt.lower_rad && q[j] <= jt.upper_rad)) {
      std::ostringstream d;
      d << "joint " << j + 1 << " at " << q[j] << " rad outside [" << jt.lower_rad << ", "
        << jt.upper_rad << "]";
      return {PlanStatus::kJointLimit, k, tr.finger, -1, static_cast<double>(j), d.str()};
    }
  }
  return {};
}

// Every branch indicator of sample k above its singularity margin.
PlanCheck CheckSingularMargins(const BenchKinematics& bench, const PlanCheckOptions& o,
                               const FingerTrajectory& tr, int k) {
  const kinematics::BranchIndicators bi =
      kinematics::ComputeBranchIndicators(bench.model, tr.q[U(k)]);
  const std::array<std::pair<const char*, double>, 3> ind = {
      std::pair{"shoulder", std::abs(bi.shoulder) - o.shoulder_margin_sine},
      std::pair{"elbow", std::abs(bi.elbow) - o.elbow_margin_sine},
      std::pair{"wrist", std::abs(bi.wrist) - o.wrist_margin_sine}};
  for (const auto& [name, slack] : ind)
    if (slack < 0.0) {
      const double sine = name[0] == 's'   ? std::abs(bi.shoulder)
                          : name[0] == 'e' ? std::abs(bi.elbow)
                                           : std::abs(bi.wrist);
      return {PlanStatus::kNearSingular,
              k,
              tr.finger,
              -1,
              sine,
              Describe((std::string(name) + " sine").c_str(), sine)};
    }
  return {};
}

// The joint speed from sample k − 1 to k (k > 0) within the limit.
PlanCheck CheckJointSpeed(const PlanCheckOptions& o, const FingerTrajectory& tr, int k, double dt) {
  const double speed = (tr.q[U(k)] - tr.q[U(k - 1)]).cwiseAbs().maxCoeff() / dt;
  if (speed > o.max_joint_speed_rad_s)
    return {PlanStatus::kJointSpeed,
            k,
            tr.finger,
            -1,
            speed,
            Describe("joint speed (rad/s)", speed)};
  return {};
}

// The arm of finger i clear of every later finger's at sample k (after the
// first sample, pairs that both hold are not measured again).
PlanCheck CheckArmClearance(const ManipulationPlan& plan, const PlanCheckOptions& o,
                            const std::vector<ArmCapsuleSet>& caps, int i, int k) {
  const int k_fingers = static_cast<int>(plan.fingers.size());
  for (int j = i + 1; j < k_fingers; ++j) {
    if (k > 0 && !plan.fingers[U(i)].moving && !plan.fingers[U(j)].moving) continue;
    const Clearance c = CapsuleClearance(caps[U(i)], caps[U(j)]);
    if (c.distance < o.min_arm_clearance_m) {
      const int fi = plan.fingers[U(i)].finger, fj = plan.fingers[U(j)].finger;
      std::ostringstream d;
      d << PartName(c.part_a, fi) << " and " << PartName(c.part_b, fj) << ": clearance "
        << c.distance << " m (min " << o.min_arm_clearance_m << " m)";
      return {PlanStatus::kArmCollision, k, fi, fj, c.distance, d.str()};
    }
  }
  return {};
}

// The links of finger i's arm (not its tip ball) clear of the ball at
// sample k. (A cube plan's object frame is a face's, and the plan does not
// carry the cube's size: the simulator reports what this misses.)
PlanCheck CheckObjectClearance(const Grasp& grasp, const ManipulationPlan& plan,
                               const PlanCheckOptions& o, const ArmCapsuleSet& caps, int i, int k) {
  const Vector3 centre = plan.X_PO[U(k)].translation();
  for (int cap = 0; cap < kTipCapsule; ++cap) {
    const Capsule& cp = caps[U(cap)];
    const double c = SegmentDistance(cp.a, cp.b, centre, centre) - cp.radius - grasp.object.radius;
    if (c < o.min_object_clearance_m) {
      const int f = plan.fingers[U(i)].finger;
      std::ostringstream d;
      d << PartName(cap, f) << ": " << c << " m from the ball (min " << o.min_object_clearance_m
        << " m)";
      return {PlanStatus::kObjectCollision, k, f, -1, c, d.str()};
    }
  }
  return {};
}

// Every part of finger i's arm clear of the platform and of the bench's
// furniture under this object at sample k: links by min_fixture_clearance_m,
// the tip ball out of them.
PlanCheck CheckFixtureClearance(const Grasp& grasp, const ManipulationPlan& plan,
                                const PlanCheckOptions& o, const ArmCapsuleSet& caps, int i,
                                int k) {
  const bool ball = grasp.object.kind == ObjectSurface::Kind::kSphere;
  const int f = plan.fingers[U(i)].finger;
  const auto refuse = [&](int cap, const std::string& what, double c, double min) {
    std::ostringstream d;
    d << PartName(cap, f) << ": " << c << " m from the " << what << " (min " << min << " m)";
    return PlanCheck{PlanStatus::kFixtureCollision, k, f, -1, c, d.str()};
  };
  for (int cap = 0; cap < kCapsules; ++cap) {
    const Capsule& cp = caps[U(cap)];
    // The column stands on the platform (and is not moved by any joint).
    const double min = cap == kTipCapsule ? 0.0 : o.min_fixture_clearance_m;
    if (cap != 0) {
      const double c = std::min(cp.a.z(), cp.b.z()) - cp.radius - o.platform_z_m;
      if (c < min) return refuse(cap, "platform", c, min);
    }
    for (const FixtureBox& fx : o.fixtures) {
      if ((fx.under == FixtureBox::Under::kBall && !ball) ||
          (fx.under == FixtureBox::Under::kCube && ball))
        continue;
      if (SegmentDistance(cp.a, cp.b, fx.centre_P, fx.centre_P) - cp.radius -
              fx.half_extents_m.norm() >=
          min)
        continue;
      const double c =
          SegmentBoxDistance(cp.a, cp.b, fx.centre_P, fx.half_extents_m) - cp.radius;
      if (c < min) return refuse(cap, fx.name, c, min);
    }
  }
  return {};
}

}  // namespace

double ArmClearance(const BenchKinematics& bench, const ArmGeometry& geometry, int finger_a,
                    const JointVector& q_a, int finger_b, const JointVector& q_b) {
  return CapsuleClearance(ArmCapsules(bench, geometry, finger_a, q_a),
                          ArmCapsules(bench, geometry, finger_b, q_b))
      .distance;
}

HeldContactError MeasureHeldContacts(const BenchKinematics& bench, const Grasp& grasp,
                                     const ManipulationPlan& plan) {
  HeldContactError e;
  if (plan.kind != PlanKind::kFixedPoint) return e;
  for (const FingerTrajectory& tr : plan.fingers) {
    if (!tr.moving || tr.q.empty()) continue;
    const MeasuredContact m0 =
        ContactFromJoints(bench, tr.finger, tr.q.front(), plan.X_PO.front(), grasp.object);
    for (std::size_t k = 0; k < tr.q.size(); ++k) {
      const MeasuredContact m =
          ContactFromJoints(bench, tr.finger, tr.q[k], plan.X_PO[k], grasp.object);
      e.centre_m = std::max(e.centre_m, (m.p_OF - m0.p_OF).norm());
      e.depth_m = std::max(e.depth_m, std::abs(m.depth_m - grasp.squeeze_m));
    }
  }
  return e;
}

PlanCheck CheckPlan(const BenchKinematics& bench, const Grasp& grasp, const ManipulationPlan& plan,
                    const PlanCheckOptions& o) {
  const int samples = plan.samples();
  const int k_fingers = static_cast<int>(plan.fingers.size());
  const bool ball = grasp.object.kind == ObjectSurface::Kind::kSphere;
  std::vector<ArmCapsuleSet> caps(U(k_fingers));
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < k_fingers; ++i) {
      const FingerTrajectory& tr = plan.fingers[U(i)];
      PlanCheck c = CheckJointLimits(bench, tr, k);
      if (c.ok()) c = CheckSingularMargins(bench, o, tr, k);
      if (c.ok() && k > 0) c = CheckJointSpeed(o, tr, k, plan.sample_period_s);
      if (!c.ok()) return c;
      if (k == 0 || tr.moving) caps[U(i)] = ArmCapsules(bench, o.arm, tr.finger, tr.q[U(k)]);
    }
    for (int i = 0; i < k_fingers; ++i) {
      PlanCheck c = CheckArmClearance(plan, o, caps, i, k);
      const bool measure = k == 0 || plan.fingers[U(i)].moving;
      if (c.ok() && measure && ball) c = CheckObjectClearance(grasp, plan, o, caps[U(i)], i, k);
      if (c.ok() && measure) c = CheckFixtureClearance(grasp, plan, o, caps[U(i)], i, k);
      if (!c.ok()) return c;
    }
  }
  return plan.build;
}

}  // namespace tactus::planning
