#include "tactus/planning/manipulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "tactus/core/error.h"
#include "tactus/core/se3.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/planning/systems.h"
#include "sample_ik.h"

namespace tactus::planning {
namespace detail {

// IK of one sample's fingertip pose, nearest q_prev; a status when it fails.
// `branch` (single-branch IK only, may be null): in, the branch of q_prev
// (> 7: unknown, computed from q_prev); out, the branch of *q.
PlanStatus SolveSample(const kinematics::BenchKinematics& bench, const Pose& X_Sf,
                       const JointVector& q_prev, JointVector* q, double* value,
                       const ReconfigurationOptions* fast, std::uint8_t* branch,
                       SampleTrig* trig) {
  auto keep_trig = [trig](const kinematics::IkSolution& s) {
    if (trig != nullptr) {
      trig->cos_q = s.cos_q;
      trig->sin_q = s.sin_q;
    }
  };
  if (fast != nullptr && fast->single_branch_ik) {
    // The previous sample's branch alone; accepted when it is clearly the
    // nearest (away from the singular sets where branches meet). The branch
    // of an accepted solution is the one asked for (its sines are ≥ the
    // margin, so the indicators' signs are that branch's), so a caller that
    // keeps it skips BranchOf's forward kinematics on the next sample.
    const std::uint8_t b = branch != nullptr && *branch <= 7u
                               ? *branch
                               : kinematics::BranchOf(bench.model, q_prev);
    if (const std::optional<kinematics::IkSolution> one =
            kinematics::SolveIkBranch(bench.model, X_Sf, b, bench.ik)) {
      const kinematics::IkSolution& s = *one;
      const double m = fast->single_branch_min_sine;
      JointVector q_near;
      double step = 0.0;
      if (s.shoulder_sine >= m && s.elbow_sine >= m && s.wrist_sine >= m &&
          kinematics::RepresentativeNear(bench.model, s, q_prev, bench.continuity, &q_near,
                                         &step) &&
          step <= bench.continuity.max_joint_step_rad) {
        *q = q_near;
        if (branch != nullptr) *branch = b;
        keep_trig(s);
        return PlanStatus::kOk;
      }
    }
  }
  const kinematics::IkSolutions sols = kinematics::SolveIk(bench.model, X_Sf, bench.ik);
  if (sols.status != kinematics::IkStatus::kOk) return PlanStatus::kUnreachable;
  if (const std::optional<int> k =
          kinematics::NearestSolution(bench.model, sols, q_prev, bench.continuity, q)) {
    if (branch != nullptr) *branch = kinematics::BranchOf(bench.model, *q);
    keep_trig(sols.solutions[static_cast<std::size_t>(*k)]);
    return PlanStatus::kOk;
  }
  kinematics::NearestOptions relaxed = bench.continuity;
  relaxed.max_joint_step_rad = std::numeric_limits<double>::infinity();
  JointVector q_any;
  if (kinematics::NearestSolution(bench.model, sols, q_prev, relaxed, &q_any)) {
    *value = (q_any - q_prev).cwiseAbs().maxCoeff();
    return PlanStatus::kDiscontinuous;
  }
  *value = 0.0;
  return PlanStatus::kJointLimit;  // every solution is outside the limits
}

const char* SampleDetail(PlanStatus s) {
  switch (s) {
    case PlanStatus::kUnreachable:
      return "no IK solution for the sample's pose";
    case PlanStatus::kDiscontinuous:
      return "nearest IK solution needs a joint move over the continuity guard (rad)";
    case PlanStatus::kJointLimit:
      return "every IK solution is outside the joint limits";
    default:
      return "";
  }
}

void AppendHolders(const Pose& X_PO, ManipulationPlan* plan) {
  plan->X_PO.push_back(X_PO);
  for (FingerTrajectory& other : plan->fingers)
    if (!other.moving) {
      other.q.push_back(other.q.back());
      other.contact.push_back(other.contact.back());
      if (!other.face.empty()) other.face.push_back(other.face.back());
    }
}

}  // namespace detail

namespace {

using contact::FingerModel;
using contact::ObjectSurface;
using kinematics::BenchKinematics;
using detail::SampleDetail;
using detail::SolveSample;

constexpr double kPi = std::numbers::pi;

std::size_t U(int i) { return static_cast<std::size_t>(i); }

double TipRadius(const BenchKinematics& bench, int finger) { return bench.tip_radius_m[U(finger)]; }

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

// x − y with the angular coordinates wrapped (v_f, and ψ always; u_o, v_o
// only on a sphere: on a plane they are metres).
ContactCoords ContactDifference(const ContactCoords& x, const ContactCoords& y,
                                const ObjectSurface& object) {
  ContactCoords d = x - y;
  d[1] = WrapAngle(d[1]);
  d[4] = WrapAngle(d[4]);
  if (object.kind == ObjectSurface::Kind::kSphere) d[3] = WrapAngle(d[3]);
  return d;
}

std::string Describe(const char* what, double value) {
  std::ostringstream s;
  s << what << ' ' << value;
  return s.str();
}

void ValidateGrasp(const BenchKinematics& bench, const Grasp& g) {
  if (g.contacts.empty() || g.contacts.size() > U(kinematics::kNumFingers))
    throw InvalidArgument("grasp: expected 1.." + std::to_string(kinematics::kNumFingers) +
                          " contacts, got " + std::to_string(g.contacts.size()));
  if (g.object.kind != ObjectSurface::Kind::kPlane && !(g.object.radius > 0.0))
    throw InvalidArgument("grasp: object (sphere or edge) radius must be > 0, got " +
                          std::to_string(g.object.radius));
  std::array<bool, kinematics::kNumFingers> used{};
  for (const GraspContact& c : g.contacts) {
    if (c.finger < 0 || c.finger >= kinematics::kNumFingers)
      throw InvalidArgument("grasp: finger index " + std::to_string(c.finger) + " outside [0, 3]");
    if (used[U(c.finger)])
      throw InvalidArgument("grasp: finger " + std::to_string(c.finger + 1) + " appears twice");
    used[U(c.finger)] = true;
    if (!c.x.allFinite())
      throw InvalidArgument("grasp: contact of finger " + std::to_string(c.finger + 1) +
                            " is not finite");
    if (std::abs(c.x[0]) >= kPi / 2 ||
        (g.object.kind != ObjectSurface::Kind::kPlane && std::abs(c.x[2]) >= kPi / 2))
      throw InvalidArgument("grasp: contact of finger " + std::to_string(c.finger + 1) +
                            " is outside the chart (|u| < pi/2)");
    const double r_f = TipRadius(bench, c.finger);
    if (!(g.squeeze_m >= 0.0) || !(g.squeeze_m < r_f))
      throw InvalidArgument("grasp: squeeze_m " + std::to_string(g.squeeze_m) +
                            " outside [0, r_f = " + std::to_string(r_f) + ")");
  }
}

void ValidateOptions(const ManipulationOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InvalidArgument(std::string(name) + " must be finite and > 0, got " +
                            std::to_string(v));
  };
  positive(o.sample_period_s, "sample_period_s");
  positive(o.object_angular_speed_rad_s, "object_angular_speed_rad_s");
  positive(o.object_linear_speed_m_s, "object_linear_speed_m_s");
  positive(o.rolling_speed_rad_s, "rolling_speed_rad_s");
  positive(o.checks.max_joint_speed_rad_s, "checks.max_joint_speed_rad_s");
  const ReconfigurationOptions& r = o.reconfiguration;
  if (r.sub_moves < 1)
    throw InvalidArgument("reconfiguration.sub_moves must be >= 1, got " +
                          std::to_string(r.sub_moves));
  if (!(r.finger_return >= 0.0 && r.finger_return <= 1.0))
    throw InvalidArgument("reconfiguration.finger_return must be in [0, 1], got " +
                          std::to_string(r.finger_return));
  if (!(r.speed_fraction > 0.0 && r.speed_fraction <= 1.0))
    throw InvalidArgument("reconfiguration.speed_fraction must be in (0, 1], got " +
                          std::to_string(r.speed_fraction));
  if (!(r.single_branch_min_sine >= 0.0 && r.single_branch_min_sine <= 1.0))
    throw InvalidArgument("reconfiguration.single_branch_min_sine must be in [0, 1], got " +
                          std::to_string(r.single_branch_min_sine));
  if (r.intermediate_passes < 0)
    throw InvalidArgument("reconfiguration.intermediate_passes must be >= 0, got " +
                          std::to_string(r.intermediate_passes));
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw InvalidArgument(std::string("reconfiguration.") + name +
                            " must be finite and >= 0, got " + std::to_string(v));
  };
  non_negative(r.sample_period_s, "sample_period_s");
  non_negative(r.max_interpolation_error_m, "max_interpolation_error_m");
  non_negative(r.max_joint_accel_rad_s2, "max_joint_accel_rad_s2");
  if (r.max_samples < 1)
    throw InvalidArgument("reconfiguration.max_samples must be >= 1, got " +
                          std::to_string(r.max_samples));
}

// --- capsules -----------------------------------------------------------------

struct Capsule {
  Vector3 a, b;
  double radius;
};
constexpr int kCapsules = 6;  // column, upper arm, elbow, forearm, finger, tip ball
constexpr int kTipCapsule = 5;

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

double CapsuleClearance(const std::array<Capsule, kCapsules>& a,
                        const std::array<Capsule, kCapsules>& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Capsule& ca : a)
    for (const Capsule& cb : b)
      best = std::min(best, SegmentDistance(ca.a, ca.b, cb.a, cb.b) - ca.radius - cb.radius);
  return best;
}

// The finger centre F in the station frame at joints q: the forward
// kinematics of the point alone (each joint, last first, turns it about its
// axis by Rodrigues' formula), without composing poses; equal to
// ForwardKinematics(q, X_fF).translation() to rounding.
// The finger centre in the station at the joints whose cosines and sines
// are (c, s): forward kinematics of one point, Rodrigues joint by joint.
Vector3 FingerCentreInStation(const BenchKinematics& bench, int finger, const JointVector& cq,
                              const JointVector& sq) {
  const auto& m = bench.model;
  Vector3 p = (m.X_Sf_zero() * bench.X_fF(finger)).translation();
  for (int i = kinematics::kNumJoints - 1; i >= 0; --i) {
    const kinematics::RevoluteJoint& j = m.joint(i);
    const double c = cq[i], s = sq[i];
    const Vector3 v = p - j.q_S;
    p = j.q_S + c * v + s * j.w_S.cross(v) + ((1.0 - c) * j.w_S.dot(v)) * j.w_S;
  }
  return p;
}

// Contact-coordinate rates for rolling on a plane face or an edge at
// (ω_x, ω_y) (Montana, eq. 3.25).
ContactCoords FlatRollingRates(const ContactCoords& x, double r_f, const ObjectSurface& object,
                               double wx, double wy) {
  Eigen::Matrix<double, 6, 1> V;
  V << 0.0, 0.0, 0.0, wx, wy, 0.0;
  const contact::SurfaceMetric<double> o = object.kind == ObjectSurface::Kind::kEdge
                                               ? contact::EdgeMetric(object.radius)
                                               : contact::PlaneMetric<double>();
  return contact::ContactRates<double>(contact::SphereMetric(r_f, x[0]), o, x[4], V);
}

// The same on any object at x, whose trigonometry is `t` (on the ball the
// rates come from it alone).
ContactCoords RollingRates(const ContactCoords& x, const contact::ContactTrig& t, double r_f,
                           const ObjectSurface& object, double wx, double wy) {
  return object.kind == ObjectSurface::Kind::kSphere
             ? contact::SphereRollingRates(t, r_f, object.radius, wx, wy)
             : FlatRollingRates(x, r_f, object, wx, wy);
}

// One RK4 step on a plane face or an edge; `k1` (may be null) is the rates
// at x when the caller has them.
ContactCoords Rk4Roll(const ContactCoords& x, double r_f, const ObjectSurface& object, double wx,
                      double wy, double h, const ContactCoords* k1_at_x) {
  const ContactCoords k1 =
      k1_at_x != nullptr ? *k1_at_x : FlatRollingRates(x, r_f, object, wx, wy);
  const ContactCoords k2 = FlatRollingRates(x + 0.5 * h * k1, r_f, object, wx, wy);
  const ContactCoords k3 = FlatRollingRates(x + 0.5 * h * k2, r_f, object, wx, wy);
  const ContactCoords k4 = FlatRollingRates(x + h * k3, r_f, object, wx, wy);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Where execution stands along the SUPCI segments: segment index, rolling
// left in it (rad at unit speed) and the contact coordinates.
struct RollCursor {
  std::size_t seg = 0;
  double left = 0.0;
  ContactCoords x = ContactCoords::Zero();
};

bool Done(const RollCursor& c, const std::vector<Segment>& segments) {
  return c.seg >= segments.size();
}

// Rolls `amount` rad (≤ c.left) along the current segment: on the ball in
// closed form (one input at a time, contact::SphereRollOneInput), on a plane
// face by RK4 in steps of at most `max_step` rad; moves to the next segment
// when this one is used up. `rates` (may be null): the rolling rates at c.x
// for this segment's input. `trig` is TrigOf(c.x) and becomes that of the
// end (on the ball from the closed-form roll).
void RollWithin(RollCursor& c, double amount, const std::vector<Segment>& segments, double r_f,
                const ObjectSurface& object, double max_step, const ContactCoords* rates,
                contact::ContactTrig* trig) {
  const Segment& s = segments[c.seg];
  const double wx = s.input == 0 ? s.value : 0.0, wy = s.input == 1 ? s.value : 0.0;
  if (object.kind == ObjectSurface::Kind::kSphere) {
    const contact::ContactTrig start = *trig;
    c.x = contact::SphereRollOneInput(c.x, start, r_f, object.radius, wx, wy, amount, trig);
  } else {
    const int steps = std::max(1, static_cast<int>(std::ceil(amount / max_step)));
    for (int j = 0; j < steps; ++j)
      c.x = Rk4Roll(c.x, r_f, object, wx, wy, amount / steps, j == 0 ? rates : nullptr);
    *trig = contact::TrigOf(c.x);
  }
  c.left -= amount;
  if (c.left <= 0.0) {
    ++c.seg;
    c.left = c.seg < segments.size() ? segments[c.seg].duration_s : 0.0;
  }
}

// The target with its finger coordinates moved back only `finger_return` of
// the way from where rolling (u_o, v_o) straight to the target's would leave
// them (first order: g₁, g₂ at the start, object rows solved for ω).
ContactCoords PartialReturnTarget(const DriftlessSystem& system, const ContactCoords& x0,
                                  const ContactCoords& target, double finger_return) {
  if (finger_return >= 1.0) return target;
  Eigen::Matrix<double, 5, 2> g;
  g.col(0) = system.Field(0, StateVector(x0));
  g.col(1) = system.Field(1, StateVector(x0));
  const Eigen::Matrix2d g_o = g.middleRows<2>(2);
  const Eigen::Vector2d omega = g_o.fullPivLu().solve((target - x0).segment<2>(2));
  const ContactCoords rolled = x0 + g * omega;
  ContactCoords out = target;
  for (int i : {0, 1, 4}) out[i] = rolled[i] + finger_return * (target[i] - rolled[i]);
  return out;
}

}  // namespace

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kUnreachable:
      return "unreachable";
    case PlanStatus::kDiscontinuous:
      return "discontinuous";
    case PlanStatus::kSingularRates:
      return "singular_rates";
    case PlanStatus::kSteeringFailed:
      return "steering_failed";
    case PlanStatus::kJointLimit:
      return "joint_limit";
    case PlanStatus::kNearSingular:
      return "near_singular";
    case PlanStatus::kJointSpeed:
      return "joint_speed";
    case PlanStatus::kArmCollision:
      return "arm_collision";
    case PlanStatus::kObjectCollision:
      return "object_collision";
  }
  return "unknown";
}

namespace {

// The finger centre at rigid contact moved squeeze_m into the object.
void Squeeze(double r_f, const ObjectSurface& object, double squeeze_m, Pose* X_OF) {
  // The object's Gauss z points into the object (docs/contact.md): −ĉ(u_o, v_o)
  // on the sphere chart c = r ĉ, +z on a plane face. On the sphere the centre
  // at rigid contact is (r_o + r_f) ĉ, so moving it squeeze_m along −ĉ scales
  // it (no second evaluation of ĉ).
  if (object.kind == ObjectSurface::Kind::kSphere) {
    X_OF->translation() *= 1.0 - squeeze_m / (object.radius + r_f);
  } else if (object.kind == ObjectSurface::Kind::kEdge) {
    // Toward the edge's axis (0, y, ρ), in the plane across the edge.
    const Vector3 p = X_OF->translation();
    const Vector3 out(p.x(), 0.0, p.z() - object.radius);
    X_OF->translation() -= squeeze_m * out.normalized();
  } else {
    X_OF->translation().z() += squeeze_m;
  }
}

}  // namespace

Pose FingerCentreInObject(const ContactCoords& x, double r_f, const ObjectSurface& object,
                          double squeeze_m) {
  Pose X_OF = contact::FingerFromContact(x, r_f, object);
  Squeeze(r_f, object, squeeze_m, &X_OF);
  return X_OF;
}

Vector3 FingerCentrePointInObject(const ContactCoords& x, double r_f, const ObjectSurface& object,
                                  double squeeze_m) {
  if (object.kind == ObjectSurface::Kind::kSphere) {
    // (r_o + r_f − squeeze) ĉ(u_o, v_o), ĉ the outward normal of the chart.
    const double cu = std::cos(x[2]);
    return (object.radius + r_f - squeeze_m) *
           Vector3(cu * std::cos(x[3]), cu * std::sin(x[3]), std::sin(x[2]));
  }
  if (object.kind == ObjectSurface::Kind::kEdge) {
    // (ρ + r_f − squeeze) out from the axis (0, s, ρ) along (sin φ, 0, −cos φ).
    const double d = object.radius + r_f - squeeze_m;
    return Vector3(d * std::sin(x[2]), x[3], object.radius - d * std::cos(x[2]));
  }
  return Vector3(x[2], x[3], squeeze_m - r_f);  // below the face (its +z points inside)
}

Pose FingertipInStation(const BenchKinematics& bench, int finger, const Pose& X_PO,
                        const Pose& X_OF) {
  return bench.X_PS[U(finger)].inverse(Eigen::Isometry) * X_PO * X_OF *
         bench.X_fF(finger).inverse(Eigen::Isometry);
}

Vector3 HandCentre(const std::vector<Pose>& X_PF) {
  if (X_PF.size() < 2 || X_PF.size() > 4)
    throw InvalidArgument("HandCentre: " + std::to_string(X_PF.size()) +
                          " fingers (a hand holds with 2 to 4)");
  Vector3 centre = Vector3::Zero();
  if (X_PF.size() == 4) {
    for (const Pose& X : X_PF) centre += X.translation();
    return centre / 4.0;
  }
  Eigen::Matrix4d AtA = Eigen::Matrix4d::Zero();
  Eigen::Vector4d Atb = Eigen::Vector4d::Zero();
  for (const Pose& X : X_PF) {
    Eigen::Matrix<double, 3, 4> A;
    A << Matrix3::Identity(), -X.linear().col(0);
    AtA += A.transpose() * A;
    Atb += A.transpose() * X.translation();
  }
  return AtA.ldlt().solve(Atb).head<3>();
}

MeasuredContact ContactFromJoints(const BenchKinematics& bench, int finger, const JointVector& q,
                                  const Pose& X_PO, const ObjectSurface& object) {
  const double r_f = TipRadius(bench, finger);
  const Pose X_OF = X_PO.inverse(Eigen::Isometry) * bench.X_PS[U(finger)] *
                    kinematics::ForwardKinematics(bench.model, q, bench.X_fF(finger));
  MeasuredContact m;
  m.p_OF = X_OF.translation();
  m.x = contact::ContactFromPoses(X_OF, r_f, object);
  switch (object.kind) {
    case ObjectSurface::Kind::kSphere:
      m.depth_m = object.radius + r_f - m.p_OF.norm();
      break;
    case ObjectSurface::Kind::kEdge:
      m.depth_m = object.radius + r_f -
                  Vector3(m.p_OF.x(), 0.0, m.p_OF.z() - object.radius).norm();
      break;
    case ObjectSurface::Kind::kPlane:
      m.depth_m = r_f + m.p_OF.z();
      break;
  }
  return m;
}

namespace {

// The straight roll at ω = (ω_x, ω_y) over unit time from x (RK4; the rolls
// here are ≲ 0.3 rad).
ContactCoords RollStraight(const DriftlessSystem& system, const ContactCoords& x0,
                           const Eigen::Vector2d& w) {
  constexpr int kSteps = 32;
  const double h = 1.0 / kSteps;
  const auto rate = [&](const StateVector& x) {
    return StateVector(w[0] * system.Field(0, x) + w[1] * system.Field(1, x));
  };
  StateVector x = x0;
  for (int i = 0; i < kSteps; ++i) {
    const StateVector k1 = rate(x);
    const StateVector k2 = rate(StateVector(x + 0.5 * h * k1));
    const StateVector k3 = rate(StateVector(x + 0.5 * h * k2));
    const StateVector k4 = rate(StateVector(x + h * k3));
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return ContactCoords(x);
}

std::unique_ptr<DriftlessSystem> RollingSystem(const ObjectSurface& object, double r_f) {
  switch (object.kind) {
    case ObjectSurface::Kind::kSphere:
      return MakeSystem("sphere-sphere",
                        {{"object_radius_m", object.radius}, {"finger_radius_m", r_f}});
    case ObjectSurface::Kind::kEdge:
      return MakeSystem("sphere-edge", {{"edge_radius_m", object.radius}, {"finger_radius_m", r_f}});
    case ObjectSurface::Kind::kPlane:
      break;
  }
  return MakeSystem("sphere-plane", {{"finger_radius_m", r_f}});
}

}  // namespace

EdgeRoll EdgeRollTarget(const BenchKinematics& bench, const Grasp& grasp, int contact_index,
                        const JointVector& q_home) {
  if (grasp.object.kind != ObjectSurface::Kind::kEdge)
    throw InvalidArgument("EdgeRollTarget: the object is not an edge");
  if (contact_index < 0 || contact_index >= static_cast<int>(grasp.contacts.size()))
    throw InvalidArgument("EdgeRollTarget: contact index " + std::to_string(contact_index) +
                          " outside the grasp");
  const GraspContact& c = grasp.contacts[U(contact_index)];
  const double r_f = TipRadius(bench, c.finger);
  const std::unique_ptr<DriftlessSystem> system = RollingSystem(grasp.object, r_f);
  const Pose X_OF_home = grasp.X_PO.inverse(Eigen::Isometry) * bench.X_PS[U(c.finger)] *
                         kinematics::ForwardKinematics(bench.model, q_home, bench.X_fF(c.finger));
  const auto roll = [&](const Eigen::Vector2d& w) { return RollStraight(*system, c.x, w); };
  // The orientation first: that is what fixed-point steps use up (the wrist),
  // and the position a roll cannot restore is the edge's own displacement.
  // The position's small weight only settles what the orientation leaves.
  constexpr double kPositionWeight = 1e-3;
  const auto residual = [&](const Eigen::Vector2d& w) {
    const Pose X_OF = FingerCentreInObject(roll(w), r_f, grasp.object, grasp.squeeze_m);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = kPositionWeight * (X_OF.translation() - X_OF_home.translation()) / r_f;
    e.tail<3>() = LogSO3(X_OF_home.linear().transpose() * X_OF.linear());
    return e;
  };
  Eigen::Vector2d w = Eigen::Vector2d::Zero();
  constexpr double kDelta = 1e-6;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::Matrix<double, 6, 1> e = residual(w);
    Eigen::Matrix<double, 6, 2> J;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d d = Eigen::Vector2d::Zero();
      d[j] = kDelta;
      J.col(j) = (residual(w + d) - residual(w - d)) / (2.0 * kDelta);
    }
    const Eigen::Vector2d step = -(J.transpose() * J).ldlt().solve(J.transpose() * e);
    w += step;
    if (step.norm() < 1e-10) break;
  }
  return {w, roll(w)};
}

Matrix3 BallChartAwayFromPoles(const Matrix3& R_PO, const std::vector<Vector3>& contact_dirs_P) {
  // Candidate pole directions in the object frame: 3 axes, 6 face diagonals,
  // 4 body diagonals (one of each ± pair: a pole pair is an axis).
  static const std::array<Vector3, 13> kCandidates = [] {
    std::array<Vector3, 13> c{};
    c[0] = Vector3::UnitZ();
    c[1] = Vector3::UnitX();
    c[2] = Vector3::UnitY();
    c[3] = Vector3(1, 1, 0).normalized();
    c[4] = Vector3(1, -1, 0).normalized();
    c[5] = Vector3(1, 0, 1).normalized();
    c[6] = Vector3(1, 0, -1).normalized();
    c[7] = Vector3(0, 1, 1).normalized();
    c[8] = Vector3(0, 1, -1).normalized();
    c[9] = Vector3(1, 1, 1).normalized();
    c[10] = Vector3(1, 1, -1).normalized();
    c[11] = Vector3(1, -1, 1).normalized();
    c[12] = Vector3(-1, 1, 1).normalized();
    return c;
  }();
  // The contact directions in the object frame; the score of a pole axis is
  // the largest |sin| of latitude (|cos| of the angle to the axis).
  std::vector<Vector3> d;
  d.reserve(contact_dirs_P.size());
  for (const Vector3& v : contact_dirs_P)
    if (v.norm() > 0.0) d.push_back(R_PO.transpose() * v.normalized());
  std::size_t best = 0;
  double best_score = 2.0;
  for (std::size_t k = 0; k < kCandidates.size(); ++k) {
    double score = 0.0;
    for (const Vector3& v : d) score = std::max(score, std::abs(v.dot(kCandidates[k])));
    if (score < best_score - 1e-12) {
      best_score = score;
      best = k;
    }
    if (k == 0 && score < std::sin(45.0 * kPi / 180.0)) break;  // the material chart is clear
  }
  if (best == 0) return R_PO;
  // R_c: z_c along the chosen axis, x_c the object axis least aligned with it.
  const Vector3 z = kCandidates[best];
  const Vector3 seed_x = std::abs(z.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 x = (seed_x - seed_x.dot(z) * z).normalized();
  Matrix3 R_c;
  R_c.col(0) = x;
  R_c.col(1) = z.cross(x);
  R_c.col(2) = z;
  return R_PO * R_c;
}

std::optional<JointVector> GraspJoints(const BenchKinematics& bench, const Grasp& grasp,
                                       const GraspContact& c) {
  const Pose X_OF =
      FingerCentreInObject(c.x, TipRadius(bench, c.finger), grasp.object, grasp.squeeze_m);
  const kinematics::IkSolutions sols = kinematics::SolveIk(
      bench.model, FingertipInStation(bench, c.finger, grasp.X_PO, X_OF), bench.ik);
  JointVector q0, q;
  if (c.q_now) {
    q0 = *c.q_now;
  } else {
    const kinematics::IkSolutions start =
        kinematics::SolveIk(bench.model, bench.Acquisition("ball").X_Sf, bench.ik);
    if (!kinematics::NearestSolution(bench.model, start, JointVector::Zero(), {}, &q0))
      return std::nullopt;
  }
  if (!kinematics::NearestSolution(bench.model, sols, q0, {}, &q)) return std::nullopt;
  return q;
}

Grasp SeedBallGrasp(const std::vector<int>& fingers, double r_o, const Vector3& p_PO,
                    double squeeze_m, FingerModel model) {
  // Table 6.3.
  constexpr std::array<double, 4> kVo = {-kPi / 2, kPi / 2, 0.0, -kPi};
  Grasp g;
  g.object = ObjectSurface::Sphere(r_o);
  g.X_PO = Pose::Identity();
  g.X_PO.translation() = p_PO;
  g.squeeze_m = squeeze_m;
  for (int f : fingers) {
    if (f < 0 || f >= kinematics::kNumFingers)
      throw InvalidArgument("SeedBallGrasp: finger index " + std::to_string(f) + " outside [0, 3]");
    GraspContact c;
    c.finger = f;
    c.x << 0.0, 0.0, 0.0, kVo[U(f)], 0.0;
    c.model = model;
    g.contacts.push_back(c);
  }
  return g;
}

// --- fixed point ---------------------------------------------------------------

namespace {

// Opens a finger's trajectory at the grasp: its first sample is the IK of the
// grasp pose. False, with plan->build set, when there is none within limits.
bool StartFinger(const kinematics::BenchKinematics& bench, const Grasp& grasp,
                 const GraspContact& c, bool moving, ManipulationPlan* plan) {
  const std::optional<JointVector> q0 = GraspJoints(bench, grasp, c);
  if (!q0) {
    plan->build = {PlanStatus::kUnreachable,
                   0,
                   c.finger,
                   -1,
                   0.0,
                   "the grasp pose has no IK solution within limits"};
    return false;
  }
  FingerTrajectory tr;
  tr.finger = c.finger;
  tr.model = c.model;
  tr.moving = moving;
  tr.q.push_back(*q0);
  tr.contact.push_back(c.x);
  plan->fingers.push_back(std::move(tr));
  return true;
}

}  // namespace

ManipulationPlan PlanFixedPoint(const BenchKinematics& bench, const Grasp& grasp,
                                const ObjectMotion& motion, const ManipulationOptions& options) {
  ValidateGrasp(bench, grasp);
  ValidateOptions(options);
  if (!motion.axis_P.allFinite() || !std::isfinite(motion.angle_rad) ||
      !motion.translation_P_m.allFinite())
    throw InvalidArgument("PlanFixedPoint: motion is not finite");
  if (motion.angle_rad != 0.0 && std::abs(motion.axis_P.norm() - 1.0) > 1e-9)
    throw InvalidArgument("PlanFixedPoint: axis must be a unit vector, |axis| = " +
                          std::to_string(motion.axis_P.norm()));
  for (const GraspContact& c : grasp.contacts)
    if (c.model == FingerModel::kFrictionlessPoint)
      throw InvalidArgument("PlanFixedPoint: finger " + std::to_string(c.finger + 1) +
                            ": FPC cannot hold a contact under object motion; use PCwF, SF or CF");

  const double dt = options.sample_period_s;
  const double T = std::max(std::abs(motion.angle_rad) / options.object_angular_speed_rad_s,
                            motion.translation_P_m.norm() / options.object_linear_speed_m_s);
  const int n = std::max(1, static_cast<int>(std::ceil(T / dt - 1e-9)));
  const double total = n * dt;  // the motion spans exactly n samples
  const Vector3 w = motion.axis_P * (motion.angle_rad / total);
  const Vector3 v = motion.translation_P_m / total;
  const Matrix3 R0 = grasp.X_PO.linear();
  const Vector3 p0 = grasp.X_PO.translation();
  auto object_at = [&](double t) {
    Pose X = Pose::Identity();
    X.linear() = ExpSO3(w * t) * R0;
    X.translation() = p0 + v * t;
    return X;
  };
  auto twist_at = [&](double t) {  // V^s_PO = [ṗ − ω × p; ω]
    Twist V;
    V << v - w.cross(p0 + v * t), w;
    return V;
  };

  ManipulationPlan plan;
  plan.kind = PlanKind::kFixedPoint;
  plan.sample_period_s = dt;
  const int k_fingers = static_cast<int>(grasp.contacts.size());
  std::vector<Pose> X_OF0(U(k_fingers)), X_OC(U(k_fingers));
  for (int i = 0; i < k_fingers; ++i) {
    const GraspContact& c = grasp.contacts[U(i)];
    X_OF0[U(i)] =
        FingerCentreInObject(c.x, TipRadius(bench, c.finger), grasp.object, grasp.squeeze_m);
    X_OC[U(i)] = contact::LocalFrame(grasp.object.Geometry(c.x[2], c.x[3]));
    if (!StartFinger(bench, grasp, c, /*moving=*/true, &plan)) return plan;
  }
  plan.X_PO.push_back(grasp.X_PO);

  std::vector<JointVector> q_next(U(k_fingers));
  std::vector<ContactCoords> x_next(U(k_fingers));
  for (int k = 1; k <= n; ++k) {
    const double t_prev = (k - 1) * dt, t = k * dt;
    const Pose X_PO = object_at(t);
    for (int i = 0; i < k_fingers; ++i) {
      const GraspContact& c = grasp.contacts[U(i)];
      const Pose& X_PS = bench.X_PS[U(c.finger)];
      const JointVector& q_prev = plan.fingers[U(i)].q.back();
      Pose X_OF = X_OF0[U(i)];
      const bool rigid = c.model == FingerModel::kCompliantFinger ||
                         (options.no_rolling && c.model == FingerModel::kSoftFinger);
      if (!rigid) {
        // Orientation from the least-norm rates (midpoint rule), position put back.
        auto rates = [&](const JointVector& q, double tt, contact::JointRates* r) {
          const Pose X_SC = X_PS.inverse(Eigen::Isometry) * object_at(tt) * X_OC[U(i)];
          *r = contact::FixedContactRates(kinematics::SpatialJacobian(bench.model, q), X_PS, X_SC,
                                          twist_at(tt), c.model, options.hold_theta6,
                                          options.no_rolling);
          return r->status == contact::RateStatus::kOk;
        };
        contact::JointRates r1, r2;
        if (!rates(q_prev, t_prev, &r1) ||
            !rates(q_prev + 0.5 * dt * r1.qdot, t_prev + 0.5 * dt, &r2)) {
          plan.build = {PlanStatus::kSingularRates,   k, c.finger, -1, 0.0,
                        "FixedContactRates lost rank"};
          return plan;
        }
        const JointVector q_pred = q_prev + dt * r2.qdot;
        const Pose X_PF_pred =
            X_PS * kinematics::ForwardKinematics(bench.model, q_pred, bench.X_fF(c.finger));
        X_OF.linear() = X_PO.linear().transpose() * X_PF_pred.linear();
        // translation stays X_OF0's: the centre keeps its place in O.
      }
      double value = 0.0;
      const PlanStatus s = SolveSample(bench, FingertipInStation(bench, c.finger, X_PO, X_OF),
                                       q_prev, &q_next[U(i)], &value);
      if (s != PlanStatus::kOk) {
        plan.build = {s, k, c.finger, -1, value, SampleDetail(s)};
        return plan;
      }
      x_next[U(i)] = contact::ContactFromPoses(X_OF, TipRadius(bench, c.finger), grasp.object);
    }
    for (int i = 0; i < k_fingers; ++i) {
      plan.fingers[U(i)].q.push_back(q_next[U(i)]);
      plan.fingers[U(i)].contact.push_back(x_next[U(i)]);
    }
    plan.X_PO.push_back(X_PO);
  }
  return plan;
}

// --- reconfiguration -------------------------------------------------------------

namespace {

// Rolls the moving finger's contact along SUPCI segments as the passes
// produce them, sample by sample, each through the IK; SUPCI's passes end
// where this execution ends (Steer's PassExecutor), so each segment is
// integrated once.
//
// No sample spans a segment switch: the joints turn there, and the
// streamer's straight line between samples would cut the corner. Within a
// segment the samples are equal, at most rolling_speed_rad_s · Δt each, and
// shrunk where a joint would pass the speed cap or where the straight line
// between two samples' joints leaves the rolled path by more than
// max_interpolation_error_m at the midpoint (the streamer interpolates
// motor counts, linear in the joints, between segment ends).
class RollingSampler {
 public:
  RollingSampler(const BenchKinematics& bench, const Grasp& grasp, const GraspContact& moving,
                 int contact_index, double r_f, const ManipulationOptions& options,
                 ManipulationPlan* plan)
      : bench_(bench),
        grasp_(grasp),
        ro_(options.reconfiguration),
        plan_(*plan),
        tr_(plan->fingers[U(contact_index)]),
        finger_(moving.finger),
        r_f_(r_f),
        sphere_(grasp.object.kind == ObjectSurface::Kind::kSphere),
        edge_(grasp.object.kind == ObjectSurface::Kind::kEdge),
        dt_(plan->sample_period_s),
        nominal_(dt_ * options.rolling_speed_rad_s),
        speed_cap_(ro_.speed_fraction * options.checks.max_joint_speed_rad_s),
        max_step_(options.steering.flow_step_s),
        bound_(ro_.max_interpolation_error_m),
        adapt_(ro_.limit_joint_speed || bound_ > 0.0),
        corner_cap_(0.5 * ro_.max_joint_accel_rad_s2 * dt_),
        X_SO_(bench.X_PS[U(moving.finger)].inverse(Eigen::Isometry) * grasp.X_PO),
        X_Ff_(bench.X_fF(moving.finger).inverse(Eigen::Isometry)),
        reach_(nominal_) {
    cursor_.x = moving.x;
    const JointVector& q0 = plan->fingers[U(contact_index)].q.back();
    trig_prev_.cos_q = q0.array().cos();
    trig_prev_.sin_q = q0.array().sin();
    trig_at_cursor_ = contact::TrigOf(moving.x);
  }

  // Reserves the trajectories for about `samples` more samples.
  void Reserve(std::size_t samples) {
    const std::size_t n = tr_.q.size() + samples + 1;
    for (FingerTrajectory& f : plan_.fingers) {
      f.q.reserve(n);
      f.contact.reserve(n);
    }
    plan_.X_PO.reserve(n);
  }

  // Appends `segments` (one pass, from the current contact) to the plan and
  // samples them; the contact where they end, or nothing when a sample
  // failed (plan.build says why).
  std::optional<StateVector> Execute(const std::vector<Segment>& segments) {
    const bool resume = Finished();
    // This pass's first-sample ratios predict the next pass's: consecutive
    // passes (sub-moves a fraction of a degree apart) run the same sequence
    // from nearly the same contact.
    previous_pass_.swap(this_pass_);
    this_pass_.assign(segments.size(), FirstSample{});
    pass_start_ = plan_.segments.size();
    plan_.segments.insert(plan_.segments.end(), segments.begin(), segments.end());
    if (resume && !Finished()) cursor_.left = plan_.segments[cursor_.seg].duration_s;
    while (!Finished()) {
      if (!SampleOnce()) return std::nullopt;
    }
    return StateVector(cursor_.x);
  }

  std::size_t samples() const { return tr_.q.size(); }

 private:
  bool Finished() const { return Done(cursor_, plan_.segments); }

  // Joint-speed cap of a sample: next to a switch (or the start or end, at
  // rest) the joints turn or stop within one streamer segment, half the
  // velocity change each side.
  double CapAt(bool at_switch) const {
    return at_switch && corner_cap_ > 0.0 ? std::min(speed_cap_, corner_cap_) : speed_cap_;
  }

  // Joint speed per unit rolling of the first sample of the segment at the
  // same place in the previous pass, when that segment had the same input;
  // 0 when there is none.
  double PredictedFirstRatio(std::size_t seg_index) const {
    if (seg_index < pass_start_) return 0.0;
    const std::size_t i = seg_index - pass_start_;
    if (i >= previous_pass_.size()) return 0.0;
    const FirstSample& f = previous_pass_[i];
    return f.input == plan_.segments[seg_index].input ? f.ratio : 0.0;
  }

  bool Fail(PlanStatus st, int k, double value, const char* why) {
    plan_.build = {st, k, finger_, -1, value, why};
    return false;
  }

  // One sample: the next stretch of the current segment.
  bool SampleOnce() {
    constexpr int kMaxAttempts = 40;
    const int k = ++k_;
    if (k > ro_.max_samples)
      return Fail(PlanStatus::kJointSpeed, k, static_cast<double>(k),
                  "the rolling needs more samples than reconfiguration.max_samples");
    const bool segment_start = cursor_.left == plan_.segments[cursor_.seg].duration_s;
    const std::size_t seg_index = cursor_.seg;
    const Segment& seg = plan_.segments[seg_index];
    if (segment_start) {  // another input: the joints' speed ratio changes
      reach_ = nominal_;
      ratio_ = PredictedFirstRatio(seg_index);
    }
    const double left = cursor_.left;
    double amount = left / std::max(1.0, std::ceil(left / reach_ - 1e-9));
    // Sized to the cap from the predicted joint speed per unit rolling, so
    // that the cap seldom has to shrink a solved attempt (an IK and a roll
    // each time). Only a sample predicted clearly over the cap is shrunk,
    // and to just under it: a prediction is a few per cent off either way,
    // and shrinking on a wrong one would cost samples (time on the arm). A
    // prediction too low is caught below as before.
    if (ro_.limit_joint_speed && ratio_ > 0.0) {
      const double cap = CapAt(segment_start || amount == left);
      if (ratio_ * amount > kPredictionSlack * cap) amount = kPredictedMargin * cap / ratio_;
    }
    RollCursor next;
    JointVector q;
    PlanStatus st = PlanStatus::kOk;
    double value = 0.0;
    const char* why = nullptr;
    double error = 0.0;
    double speed = 0.0;
    const double wx = seg.input == 0 ? seg.value : 0.0, wy = seg.input == 1 ? seg.value : 0.0;
    const ObjectSurface& object = grasp_.object;
    // The rolling rates at the sample's start: RK4's first stage and the
    // Hermite midpoint's start slope (carried over from the last sample's end
    // within a segment).
    if (!have_rate0_) rate0_ = RollingRates(cursor_.x, trig_at_cursor_, r_f_, object, wx, wy);
    bool have_rate1 = false;
    std::uint8_t branch = branch_prev_;
    detail::SampleTrig trig;
    contact::ContactTrig trig_end;
    for (int attempt = 0;; ++attempt) {
      next = cursor_;
      have_rate1 = false;
      // Up to the switch exactly when this sample ends the segment.
      trig_end = trig_at_cursor_;
      RollWithin(next, amount, plan_.segments, r_f_, object, max_step_, &rate0_, &trig_end);
      // Off the finger's chart, or on the ball past (or within ~5° of) its
      // chart's pole: the closed-form roll reads u_o back inside (−π/2, π/2),
      // so crossing the pole shows as v_o turning by more than π/2 in one
      // sample (≤ 0.13 rad of rolling).
      if (std::abs(next.x[0]) >= kPi / 2 || (edge_ && std::abs(next.x[2]) >= kPi / 2) ||
          (sphere_ && (std::abs(next.x[2]) >= kPi / 2 ||
                       std::abs(next.x[3] - cursor_.x[3]) > kPi / 2))) {
        st = PlanStatus::kSteeringFailed;
        value = next.x[0];
        break;
      }
      // The pose and the end rates share the end's trigonometry (on the
      // ball the closed-form roll's).
      Pose X_OF = contact::FingerFromContact(next.x, trig_end, r_f_, object);
      Squeeze(r_f_, object, grasp_.squeeze_m, &X_OF);
      branch = branch_prev_;
      ++plan_.sample_attempts;
      // FingertipInStation with its constant factors taken out of the loop.
      st = SolveSample(bench_, X_SO_ * X_OF * X_Ff_, tr_.q.back(), &q, &value, &ro_, &branch,
                       &trig);
      if (st == PlanStatus::kDiscontinuous && adapt_ && attempt + 1 < kMaxAttempts) {
        amount *= 0.5;  // a long step may need a large joint move; a flip stays one
        continue;
      }
      if (st != PlanStatus::kOk || !adapt_) break;
      double shrink = 1.0;
      speed = (q - tr_.q.back()).cwiseAbs().maxCoeff() / dt_;
      const double cap = CapAt(segment_start || amount == left);
      if (ro_.limit_joint_speed && speed > cap) shrink = kSpeedMargin * cap / speed;
      // A sample the speed shrinks is tried again, and its midpoint measured then.
      if (bound_ > 0.0 && shrink == 1.0) {
        // The rolled path's midpoint by cubic Hermite interpolation of the
        // contact coordinates (rates at both ends; its error, ~h⁴/384 · |x⁗|,
        // is far below the bound).
        rate1_ = RollingRates(next.x, trig_end, r_f_, object, wx, wy);
        have_rate1 = true;
        const ContactCoords x_mid =
            0.5 * (cursor_.x + next.x) + (amount / 8.0) * (rate0_ - rate1_);
        const Vector3 p_true =
            X_SO_ * FingerCentrePointInObject(x_mid, r_f_, object, grasp_.squeeze_m);
        // At the joints' midpoint: its cos and sin are the normalised sums of
        // the ends' (the joints move less than π between samples).
        JointVector c_mid = trig.cos_q + trig_prev_.cos_q, s_mid = trig.sin_q + trig_prev_.sin_q;
        for (int i = 0; i < kinematics::kNumJoints; ++i) {
          const double n = std::sqrt(c_mid[i] * c_mid[i] + s_mid[i] * s_mid[i]);
          c_mid[i] /= n;
          s_mid[i] /= n;
        }
        const Vector3 p_line = FingerCentreInStation(bench_, finger_, c_mid, s_mid);
        error = (p_line - p_true).norm();
        // The midpoint error of a smooth arc grows with the square of the step.
        if (error > bound_) shrink = std::min(shrink, 0.95 * std::sqrt(bound_ / error));
      }
      if (shrink == 1.0) break;
      if (attempt + 1 == kMaxAttempts) {
        st = PlanStatus::kJointSpeed;
        value = speed;
        why = "could not bring the joint speed and the interpolation error within bounds";
        break;
      }
      amount *= shrink;
    }
    if (st == PlanStatus::kSteeringFailed)
      return Fail(st, k, value, "the contact left the chart");
    if (st != PlanStatus::kOk) return Fail(st, k, value, why != nullptr ? why : SampleDetail(st));
    // Steps cut a thousandfold by the limits: the joints' speed per unit of
    // rolling is blowing up (a singularity ahead). Refuse now rather than
    // crawl toward max_samples.
    if (adapt_ && amount < left && amount < 1e-3 * nominal_)
      return Fail(PlanStatus::kJointSpeed, k, amount / dt_,
                  "the rolling stalls at the joint-speed limit (a singularity ahead)");
    reach_ = std::min(nominal_, 1.25 * amount);
    const bool same_segment = next.seg == seg_index;
    ratio_ = same_segment && amount > 0.0 ? speed / amount : 0.0;
    if (segment_start && seg_index >= pass_start_ && amount > 0.0)
      this_pass_[seg_index - pass_start_] = {seg.input, speed / amount};
    have_rate0_ = have_rate1 && same_segment;
    if (have_rate0_) rate0_ = rate1_;
    branch_prev_ = branch;
    trig_prev_ = trig;
    trig_at_cursor_ = trig_end;
    plan_.interpolation_error_m = std::max(plan_.interpolation_error_m, error);
    cursor_ = next;
    tr_.q.push_back(q);
    tr_.contact.push_back(cursor_.x);
    detail::AppendHolders(grasp_.X_PO, &plan_);
    return true;
  }

  const BenchKinematics& bench_;
  const Grasp& grasp_;
  const ReconfigurationOptions& ro_;
  ManipulationPlan& plan_;
  FingerTrajectory& tr_;
  const int finger_;
  const double r_f_;
  const bool sphere_;
  const bool edge_;
  const double dt_;
  const double nominal_;     // rad of rolling per sample
  const double speed_cap_;
  const double max_step_;    // RK4 step bound [rad]
  const double bound_;       // interpolation error bound [m]
  const bool adapt_;
  // Joint speed at the samples either side of a switch, so that the velocity
  // change there (and from rest at the start, to rest at the end) stays
  // within max_joint_accel_rad_s2 over one sample period.
  const double corner_cap_;
  const Pose X_SO_;
  const Pose X_Ff_;
  RollCursor cursor_;
  double reach_;  // rolling per sample that the last accepted sample allowed
  int k_ = 0;     // samples taken (1-based index of the next one's failure)
  std::uint8_t branch_prev_ = 0xff;  // IK branch of the last sample (0xff: unknown)
  detail::SampleTrig trig_prev_;     // cos and sin of the last sample's joints
  contact::ContactTrig trig_at_cursor_;  // cos and sin of cursor_.x
  ContactCoords rate0_, rate1_;      // rolling rates at the sample's start and end (unit speed)
  bool have_rate0_ = false;
  // A solved sample over a cap is shrunk to this fraction of it; one only
  // predicted over it by more than the slack, to the predicted margin. On
  // the 15 deg move along the ball and 17 other moves (+-10, 12, 15 deg on
  // u_o, v_o, psi) these gave 16 % fewer attempts for -0.1 % of arm time
  // (0.98 / 1.0: 17 % fewer, +0.3 %). docs/benchmarks.md.
  static constexpr double kSpeedMargin = 0.98;
  static constexpr double kPredictionSlack = 1.02;
  static constexpr double kPredictedMargin = 0.99;
  double ratio_ = 0.0;  // predicted joint speed per unit rolling (0: unknown)
  struct FirstSample {
    int input = -1;
    double ratio = 0.0;  // joint speed per unit rolling of a segment's first sample
  };
  std::vector<FirstSample> this_pass_, previous_pass_;  // by segment index in the pass
  std::size_t pass_start_ = 0;  // this pass's first segment in plan_.segments
};

}  // namespace

namespace {

// What PlanReconfiguration and PlanStraightRoll share: the checks of their
// inputs, the plan's header and every finger's first sample (false when a
// finger's start is out of reach: plan.build says why).
bool StartReconfiguration(const BenchKinematics& bench, const Grasp& grasp, int contact_index,
                          const ManipulationOptions& options, const char* who,
                          ManipulationPlan* plan) {
  ValidateGrasp(bench, grasp);
  ValidateOptions(options);
  if (contact_index < 0 || contact_index >= static_cast<int>(grasp.contacts.size()))
    throw InvalidArgument(std::string(who) + ": contact index " + std::to_string(contact_index) +
                          " outside [0, " + std::to_string(grasp.contacts.size()) + ")");
  const ReconfigurationOptions& ro = options.reconfiguration;
  plan->kind = PlanKind::kReconfiguration;
  plan->sample_period_s = ro.sample_period_s > 0.0 ? ro.sample_period_s : options.sample_period_s;
  plan->moving_contact = contact_index;
  const GraspContact& moving = grasp.contacts[U(contact_index)];
  for (const GraspContact& c : grasp.contacts)
    if (!StartFinger(bench, grasp, c, /*moving=*/&c == &moving, plan)) return false;
  plan->X_PO.push_back(grasp.X_PO);
  return true;
}

}  // namespace

ManipulationPlan PlanStraightRoll(const BenchKinematics& bench, const Grasp& grasp,
                                  int contact_index, const Eigen::Vector2d& omega,
                                  const ManipulationOptions& options) {
  if (!omega.allFinite()) throw InvalidArgument("PlanStraightRoll: the roll is not finite");
  ManipulationPlan plan;
  if (!StartReconfiguration(bench, grasp, contact_index, options, "PlanStraightRoll", &plan))
    return plan;
  const GraspContact& moving = grasp.contacts[U(contact_index)];
  const double r_f = TipRadius(bench, moving.finger);
  const ReconfigurationOptions& ro = options.reconfiguration;
  plan.target = RollStraight(*RollingSystem(grasp.object, r_f), moving.x, omega);
  std::vector<Segment> staircase;
  for (int i = 0; i < ro.sub_moves; ++i)
    for (int input = 0; input < 2; ++input)
      if (omega[input] != 0.0)
        staircase.push_back({input, omega[input] > 0.0 ? 1.0 : -1.0,
                             std::abs(omega[input]) / ro.sub_moves});
  RollingSampler sampler(bench, grasp, moving, contact_index, r_f, options, &plan);
  try {
    if (!staircase.empty() && !sampler.Execute(staircase)) return plan;  // plan.build says why
  } catch (const Error& e) {  // the contact left the chart
    plan.build = {PlanStatus::kSteeringFailed, 0, moving.finger, -1, 0.0, e.what()};
    return plan;
  }
  plan.steering_iterations = 1;
  const MeasuredContact end = ContactFromJoints(
      bench, moving.finger, plan.fingers[U(contact_index)].q.back(), grasp.X_PO, grasp.object);
  plan.final_contact_error =
      ContactDifference(end.x, plan.target, grasp.object).cwiseAbs().maxCoeff();
  return plan;
}

ManipulationPlan PlanReconfiguration(const BenchKinematics& bench, const Grasp& grasp,
                                     int contact_index, const ContactCoords& target,
                                     const ManipulationOptions& options) {
  if (!target.allFinite() || std::abs(target[0]) >= kPi / 2 ||
      (grasp.object.kind != ObjectSurface::Kind::kPlane && std::abs(target[2]) >= kPi / 2))
    throw InvalidArgument(
        "PlanReconfiguration: target is not finite or outside the chart (|u| < pi/2)");
  ManipulationPlan plan;
  plan.target = target;
  if (!StartReconfiguration(bench, grasp, contact_index, options, "PlanReconfiguration", &plan))
    return plan;
  const GraspContact& moving = grasp.contacts[U(contact_index)];
  const double r_f = TipRadius(bench, moving.finger);
  const ReconfigurationOptions& ro = options.reconfiguration;

  // SUPCI on the rolling system of this finger and object, in sub-moves;
  // each pass is executed by the sampler.
  const std::unique_ptr<DriftlessSystem> system = RollingSystem(grasp.object, r_f);
  const ContactCoords goal = PartialReturnTarget(*system, moving.x, target, ro.finger_return);
  plan.target = goal;
  RollingSampler sampler(bench, grasp, moving, contact_index, r_f, options, &plan);
  const PassExecutor execute = [&sampler](const StateVector&, const std::vector<Segment>& segs) {
    return sampler.Execute(segs);
  };
  StateVector x_sub = moving.x;
  // The plan keeps the passes' segments, not their record of h.
  SteeringOptions steering = options.steering;
  steering.backward_coordinates = false;
  try {
    for (int i = 1; i <= ro.sub_moves; ++i) {
      const StateVector xf =
          StateVector(moving.x + (static_cast<double>(i) / ro.sub_moves) * (goal - moving.x));
      IterativeOptions iterative = options.iterative;
      const bool last = i == ro.sub_moves;
      if (!last && ro.intermediate_passes > 0) iterative.max_iterations = ro.intermediate_passes;
      const SteeringResult r = Steer(*system, x_sub, xf, steering, iterative, &execute);
      plan.steering_iterations += r.iterations();
      plan.steering_error = r.error;
      if (r.aborted) break;  // a sample failed: plan.build says why
      x_sub = r.final_state;
      // The first sub-move's samples predict the rest.
      if (i == 1)
        sampler.Reserve(sampler.samples() * static_cast<std::size_t>(ro.sub_moves - 1) * 11 / 10);
      if (!r.converged && (last || ro.intermediate_passes == 0)) {
        plan.build = {PlanStatus::kSteeringFailed,
                      0,
                      moving.finger,
                      -1,
                      r.error,
                      "SUPCI did not reach the tolerance (sub-move " + std::to_string(i) + " of " +
                          std::to_string(ro.sub_moves) + ")"};
        break;
      }
    }
  } catch (const Error& e) {  // the state left the chart during a pass
    plan.build = {PlanStatus::kSteeringFailed, 0, moving.finger, -1, 0.0, e.what()};
    return plan;
  }
  const MeasuredContact end = ContactFromJoints(
      bench, moving.finger, plan.fingers[U(contact_index)].q.back(), grasp.X_PO, grasp.object);
  plan.final_contact_error = ContactDifference(end.x, goal, grasp.object).cwiseAbs().maxCoeff();
  return plan;
}

// --- checks -----------------------------------------------------------------------

double ArmClearance(const BenchKinematics& bench, const ArmGeometry& geometry, int finger_a,
                    const JointVector& q_a, int finger_b, const JointVector& q_b) {
  return CapsuleClearance(ArmCapsules(bench, geometry, finger_a, q_a),
                          ArmCapsules(bench, geometry, finger_b, q_b));
}

PlanCheck CheckPlan(const BenchKinematics& bench, const Grasp& grasp, const ManipulationPlan& plan,
                    const PlanCheckOptions& o) {
  const int samples = plan.samples();
  const int k_fingers = static_cast<int>(plan.fingers.size());
  const double dt = plan.sample_period_s;
  const bool ball = grasp.object.kind == ObjectSurface::Kind::kSphere;
  std::vector<std::array<Capsule, kCapsules>> caps(U(k_fingers));
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < k_fingers; ++i) {
      const FingerTrajectory& tr = plan.fingers[U(i)];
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
      const kinematics::BranchIndicators bi = kinematics::ComputeBranchIndicators(bench.model, q);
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
      if (k > 0) {
        const double speed = (q - tr.q[U(k - 1)]).cwiseAbs().maxCoeff() / dt;
        if (speed > o.max_joint_speed_rad_s)
          return {PlanStatus::kJointSpeed,
                  k,
                  tr.finger,
                  -1,
                  speed,
                  Describe("joint speed (rad/s)", speed)};
      }
      if (k == 0 || tr.moving) caps[U(i)] = ArmCapsules(bench, o.arm, tr.finger, q);
    }
    for (int i = 0; i < k_fingers; ++i) {
      for (int j = i + 1; j < k_fingers; ++j) {
        if (k > 0 && !plan.fingers[U(i)].moving && !plan.fingers[U(j)].moving) continue;
        const double c = CapsuleClearance(caps[U(i)], caps[U(j)]);
        if (c < o.min_arm_clearance_m)
          return {PlanStatus::kArmCollision, k, plan.fingers[U(i)].finger,
                  plan.fingers[U(j)].finger, c, Describe("clearance (m)", c)};
      }
      if (ball && (k == 0 || plan.fingers[U(i)].moving)) {
        const Vector3 centre = plan.X_PO[U(k)].translation();
        for (int cap = 0; cap < kTipCapsule; ++cap) {
          const Capsule& cp = caps[U(i)][U(cap)];
          const double c =
              SegmentDistance(cp.a, cp.b, centre, centre) - cp.radius - grasp.object.radius;
          if (c < o.min_object_clearance_m)
            return {PlanStatus::kObjectCollision,
                    k,
                    plan.fingers[U(i)].finger,
                    -1,
                    c,
                    Describe("link-object clearance (m)", c)};
        }
      }
    }
  }
  return plan.build;
}

ReconfigurationLimit LargestReconfiguration(const BenchKinematics& bench, const Grasp& grasp,
                                            int contact_index, const ContactCoords& direction,
                                            double max_magnitude, double resolution,
                                            double accuracy, const ManipulationOptions& options) {
  if (!(direction.norm() > 0.0) || !direction.allFinite())
    throw InvalidArgument("LargestReconfiguration: direction must be finite and nonzero");
  if (!(resolution > 0.0) || !(max_magnitude >= resolution))
    throw InvalidArgument("LargestReconfiguration: need 0 < resolution <= max_magnitude");
  if (contact_index < 0 || contact_index >= static_cast<int>(grasp.contacts.size()))
    throw InvalidArgument("LargestReconfiguration: contact index " + std::to_string(contact_index) +
                          " outside the grasp");
  const ContactCoords unit = direction.normalized();
  const ContactCoords& x0 = grasp.contacts[U(contact_index)].x;
  ReconfigurationLimit out;
  const int steps = static_cast<int>(std::floor(max_magnitude / resolution + 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double magnitude = k * resolution;
    const ManipulationPlan p =
        PlanReconfiguration(bench, grasp, contact_index, x0 + magnitude * unit, options);
    ++out.plans;
    PlanCheck c = CheckPlan(bench, grasp, p, options.checks);
    if (c.ok() && !(p.final_contact_error <= accuracy))
      c = {PlanStatus::kSteeringFailed,
           p.samples() - 1,
           p.fingers[U(contact_index)].finger,
           -1,
           p.final_contact_error,
           "final contact error over the accuracy"};
    if (!c.ok()) {
      out.first_failure = c;
      out.failing_magnitude = magnitude;
      out.failing_contact_error = p.final_contact_error;
      break;
    }
    out.magnitude = magnitude;
  }
  return out;
}

RotationLimit LargestFixedPointRotation(const BenchKinematics& bench, const Grasp& grasp,
                                        const Vector3& axis_P, double max_angle_rad,
                                        const ManipulationOptions& options) {
  ObjectMotion m;
  m.axis_P = axis_P.normalized();
  m.angle_rad = max_angle_rad;
  const ManipulationPlan plan = PlanFixedPoint(bench, grasp, m, options);
  RotationLimit out;
  out.check = CheckPlan(bench, grasp, plan, options.checks);
  const int last_good = out.check.ok() ? plan.samples() - 1 : std::max(0, out.check.sample - 1);
  if (plan.samples() == 0) return out;
  const Matrix3 dR = plan.X_PO[U(last_good)].linear() * plan.X_PO.front().linear().transpose();
  out.angle_rad = std::copysign(LogSO3(dR).norm(), max_angle_rad);
  return out;
}

}  // namespace tactus::planning
