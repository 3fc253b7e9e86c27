#include "tactus/planning/cube.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "tactus/core/error.h"
#include "tactus/core/number_text.h"

namespace tactus::planning {
namespace {

using contact::ContactVector;

constexpr double kHalfPi = std::numbers::pi / 2;

CubeFace MakeFace(int id, const char* name, double a, const Vector3& x_o, const Vector3& y_o) {
  CubeFace f;
  f.id = id;
  f.name = name;
  f.normal_out_O = -x_o.cross(y_o);
  f.X_OC = Pose::Identity();
  f.X_OC.linear().col(0) = x_o;
  f.X_OC.linear().col(1) = y_o;
  f.X_OC.linear().col(2) = -f.normal_out_O;
  f.X_OC.translation() = a * f.normal_out_O;
  return f;
}

StateVector ToState(const ContactVector<double>& x) { return StateVector(x); }

ContactVector<double> ToContact(const StateVector& x) {
  ContactVector<double> c;
  for (int k = 0; k < 5; ++k) c[k] = x[k];
  return c;
}

// One classical RK4 step of ẋ = value·g_input(x).
ContactVector<double> Rk4Step(const DriftlessSystem& plane, const Segment& s,
                              const ContactVector<double>& x, double h) {
  const auto f = [&](const ContactVector<double>& y) {
    return ToContact(StateVector(s.value * plane.Field(s.input, ToState(y))));
  };
  const ContactVector<double> k1 = f(x);
  const ContactVector<double> k2 = f(x + 0.5 * h * k1);
  const ContactVector<double> k3 = f(x + 0.5 * h * k2);
  const ContactVector<double> k4 = f(x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace

CubeGeometry::CubeGeometry(double half_width_m) : a_(half_width_m) {
  if (!std::isfinite(a_) || a_ <= 0.0)
    throw InvalidArgument("cube: half_width_m = " + ExactNumberText(a_) + " must be finite and > 0");
  const Vector3 X = Vector3::UnitX(), Y = Vector3::UnitY(), Z = Vector3::UnitZ();
  // The net of cube.h folded onto the cube: x_o is "up" in the net, y_o "right".
  faces_ = {MakeFace(1, "-y", a_, Z, X),  MakeFace(2, "+x", a_, Z, Y),
            MakeFace(3, "+y", a_, Z, -X), MakeFace(4, "-x", a_, Z, -Y),
            MakeFace(5, "+z", a_, -X, Y), MakeFace(6, "-z", a_, X, Y)};
}

const CubeFace& CubeGeometry::face(int id) const {
  if (id < 1 || id > kCubeFaceCount)
    throw InvalidArgument("cube: face " + std::to_string(id) + " outside 1..6");
  return faces_[static_cast<std::size_t>(id - 1)];
}

bool CubeGeometry::Adjacent(int a, int b) const {
  return std::abs(face(a).normal_out_O.dot(face(b).normal_out_O)) < 0.5;
}

int CubeGeometry::Opposite(int id) const {
  for (const CubeFace& f : faces_)
    if (f.normal_out_O.dot(face(id).normal_out_O) < -0.5) return f.id;
  throw Error("cube: no face opposite " + std::to_string(id));  // unreachable
}

std::array<int, 4> CubeGeometry::Neighbours(int id) const {
  std::array<int, 4> out{};
  std::size_t n = 0;
  for (const CubeFace& f : faces_)
    if (Adjacent(id, f.id)) out[n++] = f.id;
  return out;
}

int CubeGeometry::NeighbourAcross(int id, FaceSide side) const {
  const Matrix3 R = face(id).X_OC.linear();
  const Vector3 d = side == FaceSide::kXPlus    ? Vector3(R.col(0))
                    : side == FaceSide::kXMinus ? Vector3(-R.col(0))
                    : side == FaceSide::kYPlus  ? Vector3(R.col(1))
                                                : Vector3(-R.col(1));
  for (const CubeFace& f : faces_)
    if (f.normal_out_O.dot(d) > 0.5) return f.id;
  throw Error("cube: no face across a side of " + std::to_string(id));  // unreachable
}

CubeEdge CubeGeometry::Edge(int a, int b) const {
  if (!Adjacent(a, b))
    throw InvalidArgument("cube: faces " + std::to_string(a) + " and " + std::to_string(b) +
                          " share no edge");
  const CubeFace& fa = face(a);
  const CubeFace& fb = face(b);
  CubeEdge e;
  e.from = a;
  e.to = b;
  e.point_O = a_ * (fa.normal_out_O + fb.normal_out_O);
  e.axis_O = fa.normal_out_O.cross(fb.normal_out_O);
  const Matrix3 A = fa.X_OC.linear();
  const double dx = fb.normal_out_O.dot(A.col(0)), dy = fb.normal_out_O.dot(A.col(1));
  e.side_on_from = std::abs(dx) > 0.5 ? (dx > 0 ? FaceSide::kXPlus : FaceSide::kXMinus)
                                      : (dy > 0 ? FaceSide::kYPlus : FaceSide::kYMinus);
  // Folding a onto b: the rotation by π/2 about the edge takes n_a to n_b and
  // a's chart axes to A' in b's plane; b's x axis is A' turned by β about z.
  // Computed for the lower-numbered face first, so that β_ba = −β_ab exactly
  // (β = π would otherwise come out as +π both ways).
  const int lo = std::min(a, b), hi = std::max(a, b);
  const Vector3 axis = face(lo).normal_out_O.cross(face(hi).normal_out_O);
  const Matrix3 Af = Eigen::AngleAxisd(kHalfPi, axis).toRotationMatrix() * face(lo).X_OC.linear();
  const Vector3 xb = face(hi).X_OC.linear().col(0);
  const double beta = std::atan2(xb.dot(Af.col(1)), xb.dot(Af.col(0)));
  e.beta = a == lo ? beta : -beta;
  return e;
}

Pose CubeGeometry::EdgeFrame(int a, int b) const {
  const CubeEdge e = Edge(a, b);
  const Vector3& na = face(a).normal_out_O;
  const Vector3& nb = face(b).normal_out_O;
  Pose X = Pose::Identity();
  X.linear().col(0) = (na - nb) / std::sqrt(2.0);
  X.linear().col(1) = e.axis_O;
  X.linear().col(2) = -(na + nb) / std::sqrt(2.0);
  X.translation() = e.point_O;
  return X;
}

Vector3 CubeGeometry::PointOnFace(int id, double x_o, double y_o) const {
  return face(id).X_OC * Vector3(x_o, y_o, 0.0);
}

ContactVector<double> CubeGeometry::ChangeChart(int a, int b,
                                                const ContactVector<double>& x) const {
  const CubeEdge e = Edge(a, b);
  const Matrix3 R = Eigen::AngleAxisd(kHalfPi, e.axis_O).toRotationMatrix();
  const Vector3 p = PointOnFace(a, x[2], x[3]);
  const Vector3 q = face(b).X_OC.inverse(Eigen::Isometry) * (e.point_O + R * (p - e.point_O));
  ContactVector<double> y = x;
  y[2] = q.x();
  y[3] = q.y();
  y[4] = x[4] + e.beta;
  return y;
}

bool CubeGeometry::OnFace(const ContactVector<double>& x, double tol) const {
  return std::abs(x[2]) <= a_ + tol && std::abs(x[3]) <= a_ + tol;
}

Pose CubeGeometry::FingerPose(const CubeState& s, double finger_radius_m) const {
  return face(s.face).X_OC *
         contact::FingerFromContact(s.x, finger_radius_m, contact::ObjectSurface::Plane());
}

Pose CubeGeometry::PivotPose(const CubeState& s, int b, double theta,
                             double finger_radius_m) const {
  const CubeEdge e = Edge(s.face, b);
  const Matrix3 R = Eigen::AngleAxisd(theta, e.axis_O).toRotationMatrix();
  const Vector3 p = PointOnFace(s.face, s.x[2], s.x[3]);
  const Pose X0 = FingerPose(s, finger_radius_m);
  Pose X = Pose::Identity();
  X.linear() = R * X0.linear();
  X.translation() = p + R * (X0.translation() - p);
  return X;
}

void CubeGeometry::Check(const CubeState& s, const std::string& what) const {
  if (s.face < 1 || s.face > kCubeFaceCount)
    throw InvalidArgument(what + ": face " + std::to_string(s.face) + " outside 1..6");
  static const char* kNames[5] = {"u_f", "v_f", "x_o", "y_o", "psi"};
  for (int k = 0; k < 5; ++k)
    if (!std::isfinite(s.x[k]))
      throw InvalidArgument(what + ": " + kNames[k] + " = " + ExactNumberText(s.x[k]) + " is not finite");
  if (!(std::abs(s.x[0]) < kHalfPi))
    throw InvalidArgument(what + ": u_f = " + ExactNumberText(s.x[0]) +
                          " outside the fingertip chart |u_f| < pi/2");
  for (int k = 2; k < 4; ++k)
    if (std::abs(s.x[k]) > a_ * (1.0 + 1e-12))
      throw InvalidArgument(what + ": " + kNames[k] + " = " + ExactNumberText(s.x[k]) + " is off face " +
                            std::to_string(s.face) + " (|" + kNames[k] + "| <= " + ExactNumberText(a_) + ")");
}

CubeExecution ExecuteOnCube(const CubeGeometry& cube, const DriftlessSystem& plane,
                            const CubeState& x0, const std::vector<Segment>& segments,
                            double step_s, const CubeOptions& options) {
  if (plane.state_dim() != 5 || plane.num_inputs() != 2)
    throw InvalidArgument("cube: the rolling system must be sphere-on-plane (5 states, 2 inputs)");
  if (!(step_s > 0.0)) throw InvalidArgument("cube: step " + ExactNumberText(step_s) + " must be > 0");
  if (!(options.pivot_rate_rad_per_s > 0.0) || !std::isfinite(options.pivot_rate_rad_per_s))
    throw InvalidArgument("cube: pivot_rate_rad_per_s = " + ExactNumberText(options.pivot_rate_rad_per_s) +
                          " must be finite and > 0");
  cube.Check(x0, "cube start state");
  const double a = cube.half_width();
  CubeExecution run;
  CubeState s = x0;
  double t = 0.0;
  for (const Segment& seg : segments) {
    if (seg.input < 0 || seg.input >= 2)
      throw InvalidArgument("cube: segment input " + std::to_string(seg.input) + " outside [0, 2)");
    if (!(seg.duration_s > 0.0)) continue;
    CubePiece roll;
    roll.face = s.face;
    roll.segment = {seg.input, seg.value, 0.0};
    roll.start = s;
    const auto close_roll = [&] {
      roll.end = s;
      roll.duration_s = roll.segment.duration_s;
      if (roll.duration_s > 0.0) run.pieces.push_back(roll);
    };
    double remaining = seg.duration_s;
    while (remaining > 0.0) {
      const double h = std::min(step_s, remaining);
      ContactVector<double> y = Rk4Step(plane, seg, s.x, h);
      double used = h;
      bool crossed = false;
      if (!cube.OnFace(y)) {
        // Edge reached inside this step: bisect for the first time off the face.
        double lo = 0.0, hi = h;
        for (int k = 0; k < 60 && hi - lo > 1e-15 * h; ++k) {
          const double mid = 0.5 * (lo + hi);
          (cube.OnFace(Rk4Step(plane, seg, s.x, mid)) ? lo : hi) = mid;
        }
        used = hi;
        y = Rk4Step(plane, seg, s.x, used);
        crossed = true;
      }
      if (!(std::abs(y[0]) < kHalfPi))
        throw Error("cube: the fingertip contact left its chart (u_f = " + ExactNumberText(y[0]) +
                    ") on face " + std::to_string(s.face));
      remaining -= used;
      t += used;
      roll.segment.duration_s += used;
      if (!crossed) {
        s.x = y;
        continue;
      }
      // The side crossed is the coordinate farthest out; snap it onto the edge.
      const int k = std::abs(y[2]) - a >= std::abs(y[3]) - a ? 2 : 3;
      const FaceSide side = k == 2 ? (y[2] > 0 ? FaceSide::kXPlus : FaceSide::kXMinus)
                                   : (y[3] > 0 ? FaceSide::kYPlus : FaceSide::kYMinus);
      y[k] = std::copysign(a, y[k]);
      y[5 - k] = std::clamp(y[5 - k], -a, a);
      s.x = y;
      close_roll();
      if (static_cast<int>(run.switches.size()) >= options.max_switches)
        throw Error("cube: more than " + std::to_string(options.max_switches) +
                    " face switches in one execution (contact running along an edge?)");
      const int next = cube.NeighbourAcross(s.face, side);
      const CubeEdge e = cube.Edge(s.face, next);
      CubePiece pivot;
      pivot.kind = CubePiece::Kind::kPivot;
      pivot.face = s.face;
      pivot.to_face = next;
      pivot.start = s;
      // The finger turns about the edge axis; in l_f (its Gauss frame at the
      // contact, expressed through the face's frame and ψ) that is a constant
      // rolling velocity, since both the axis and l_f are fixed in the finger.
      const Matrix3 C = cube.face(s.face).X_OC.linear();
      const double c = std::cos(s.x[4]), sn = std::sin(s.x[4]);
      const Vector3 x_F = c * C.col(0) - sn * C.col(1);
      const Vector3 y_F = -sn * C.col(0) - c * C.col(1);
      pivot.omega_x = options.pivot_rate_rad_per_s * e.axis_O.dot(x_F);
      pivot.omega_y = options.pivot_rate_rad_per_s * e.axis_O.dot(y_F);
      pivot.duration_s = kHalfPi / options.pivot_rate_rad_per_s;
      CubeSwitch sw;
      sw.time_s = t;
      sw.from_face = s.face;
      sw.to_face = next;
      sw.point_O = cube.PointOnFace(s.face, s.x[2], s.x[3]);
      sw.before = s;
      s = CubeState{next, cube.ChangeChart(sw.from_face, next, s.x)};
      // The fold is exact up to rounding; keep the contact on the new face.
      s.x[2] = std::clamp(s.x[2], -a, a);
      s.x[3] = std::clamp(s.x[3], -a, a);
      sw.after = s;
      pivot.end = s;
      t += pivot.duration_s;
      run.pieces.push_back(pivot);
      run.switches.push_back(sw);
      roll = CubePiece{};
      roll.face = s.face;
      roll.segment = {seg.input, seg.value, 0.0};
      roll.start = s;
    }
    close_roll();
  }
  run.end = s;
  run.duration_s = t;
  return run;
}

ContactVector<double> GoalInChart(const CubeGeometry& cube, const CubeState& goal, int face,
                                  const ContactVector<double>& from) {
  if (goal.face == face) return goal.x;
  if (cube.Adjacent(goal.face, face)) return cube.ChangeChart(goal.face, face, goal.x);
  ContactVector<double> best = goal.x;
  double best_d = std::numeric_limits<double>::infinity();
  for (int k : cube.Neighbours(face)) {  // all four also border the opposite face
    const ContactVector<double> c =
        cube.ChangeChart(k, face, cube.ChangeChart(goal.face, k, goal.x));
    const double d = std::hypot(c[2] - from[2], c[3] - from[3]);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

CubeSteeringResult SteerOnCube(const CubeGeometry& cube, const DriftlessSystem& plane,
                               const CubeState& from, const CubeState& to,
                               const SteeringOptions& steering, const IterativeOptions& iterative,
                               const CubeOptions& options) {
  if (!(iterative.tolerance > 0.0))
    throw InvalidArgument("cube steering: tolerance " + ExactNumberText(iterative.tolerance) + " must be > 0");
  if (!(iterative.critical_distance > 0.0))
    throw InvalidArgument("cube steering: critical distance " + ExactNumberText(iterative.critical_distance) +
                          " must be > 0");
  if (iterative.max_iterations < 1)
    throw InvalidArgument("cube steering: max_iterations " +
                          std::to_string(iterative.max_iterations) + " < 1");
  cube.Check(from, "cube start state");
  cube.Check(to, "cube goal state");
  const auto error_at = [&](const CubeState& s) {
    return iterative.norm(ToState(GoalInChart(cube, to, s.face, s.x) - s.x));
  };
  CubeSteeringResult result;
  CubeState s = from;
  double error = error_at(s);
  while (error > iterative.tolerance && result.iterations() < iterative.max_iterations) {
    CubePass pass;
    pass.from = s;
    const ContactVector<double> target = GoalInChart(cube, to, s.face, s.x);
    pass.goal = target;
    if (error > iterative.critical_distance)
      pass.goal = s.x + (iterative.critical_distance / error) * (target - s.x);
    pass.plan = PlanPass(plane, ToState(s.x), ToState(pass.goal), steering);
    pass.execution =
        ExecuteOnCube(cube, plane, s, pass.plan.segments, steering.flow_step_s, options);
    s = pass.execution.end;
    error = error_at(s);
    pass.error = error;
    result.passes.push_back(std::move(pass));
  }
  result.final_state = s;
  result.error = error;
  result.converged = error <= iterative.tolerance;
  return result;
}

}  // namespace tactus::planning
