#include "tactus/contact/contact_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "tactus/core/error.h"
#include "tactus/core/se3.h"

namespace tactus::contact {
namespace {

// Contact angle from the two Gauss frames expressed in one frame (seed 5.4).
double ContactAngle(const Matrix3& G_o, const Matrix3& G_F) {
  return std::atan2(-G_o.col(0).dot(G_F.col(1)), G_o.col(0).dot(G_F.col(0)));
}

// Chart coordinates on the seed's sphere chart of the unit direction d.
void SphereCoordinates(const Vector3& d, double* u, double* v) {
  *u = std::asin(std::clamp(d.z(), -1.0, 1.0));
  *v = std::atan2(d.y(), d.x());
}

}  // namespace

Pose LocalFrame(const ChartGeometry<double>& g) {
  Pose X = Pose::Identity();
  X.linear() = g.gauss;
  X.translation() = g.point;
  return X;
}

namespace {

// X_OF from the object's and the finger's frames at the contact and cos ψ, sin ψ.
Pose FingerFromFrames(const ChartFrame<double>& go, const ChartFrame<double>& gf, double c,
                      double s) {
  // The finger's Gauss frame at the contact, expressed in O.
  Matrix3 G_F;
  G_F.col(0) = c * go.gauss.col(0) - s * go.gauss.col(1);
  G_F.col(1) = -s * go.gauss.col(0) - c * go.gauss.col(1);
  G_F.col(2) = -go.gauss.col(2);
  // R_OF G_f = G_F, and the contact points coincide.
  Pose X_OF = Pose::Identity();
  X_OF.linear() = G_F * gf.gauss.transpose();
  X_OF.translation() = go.point - X_OF.linear() * gf.point;
  return X_OF;
}

}  // namespace

Pose FingerFromContact(const ContactVector<double>& x, double r_f, const ObjectSurface& object) {
  return FingerFromFrames(object.Frame(x[2], x[3]), SphereFrame(r_f, x[0], x[1]), std::cos(x[4]),
                          std::sin(x[4]));
}

Pose FingerFromContact(const ContactVector<double>& x, const ContactTrig& t, double r_f,
                       const ObjectSurface& object) {
  const ChartFrame<double> go =
      object.kind == ObjectSurface::Kind::kSphere
          ? SphereFrameFromTrig(object.radius, t.cos[2], t.sin[2], t.cos[3], t.sin[3])
          : object.Frame(x[2], x[3]);
  return FingerFromFrames(go, SphereFrameFromTrig(r_f, t.cos[0], t.sin[0], t.cos[1], t.sin[1]),
                          t.cos[4], t.sin[4]);
}

ContactVector<double> SphereRollOneInput(const ContactVector<double>& x, double r_f, double r_o,
                                         double wx, double wy, double t) {
  ContactTrig end;
  return SphereRollOneInput(x, TrigOf(x), r_f, r_o, wx, wy, t, &end);
}

ContactVector<double> SphereRollOneInput(const ContactVector<double>& x, const ContactTrig& tx,
                                         double r_f, double r_o, double wx, double wy, double t,
                                         ContactTrig* end) {
  if (wx != 0.0 && wy != 0.0)
    throw InvalidArgument("SphereRollOneInput: one input at a time (omega_x " +
                          std::to_string(wx) + ", omega_y " + std::to_string(wy) + ")");
  const double k = r_f * r_o / (r_f + r_o);
  const double mf0 = k * wy, mf1 = -k * wx;
  const double cf = tx.cos[0], tan_uf = tx.sin[0] / tx.cos[0];
  // H(0) from the object's chart at (u_o, v_o) and ψ.
  const double cu = tx.cos[2], su = tx.sin[2], cv = tx.cos[3], sv = tx.sin[3];
  const double c = tx.cos[4], s = tx.sin[4];
  const Vector3 ex(-su * cv, -su * sv, cu), ey(-sv, cv, 0.0), n(cu * cv, cu * sv, su);
  Matrix3 H;
  H.col(0) = c * ex - s * ey;
  H.col(1) = -s * ex - c * ey;
  H.col(2) = n;
  const Vector3 omega(-mf1 / r_o, mf0 / r_o, -tan_uf * mf1 / r_f);
  const double rate = omega.norm(), angle = t * rate;
  if (angle != 0.0) H = H * RotationAbout(omega / rate, std::cos(angle), std::sin(angle));
  // Read back: ĉ = H e_z gives (u_o, v_o); H e_x · (e_x, e_y) gives (cos ψ, −sin ψ).
  const Vector3 n1 = H.col(2);
  const double cu1 = std::sqrt(n1.x() * n1.x() + n1.y() * n1.y());
  const double cv1 = n1.x() / cu1, sv1 = n1.y() / cu1, su1 = n1.z();
  const Vector3 ex1(-su1 * cv1, -su1 * sv1, cu1), ey1(-sv1, cv1, 0.0);
  const double c1 = H.col(0).dot(ex1), s1 = -H.col(0).dot(ey1);
  // v_o and ψ continue from x (each moves less than π in one roll).
  auto continue_from = [](double from, double raw) {
    constexpr double kPi = std::numbers::pi, kTwoPi = 2.0 * std::numbers::pi;
    double d = raw - from;
    if (d > kPi || d < -kPi) d = std::remainder(d, kTwoPi);
    return from + d;
  };
  ContactVector<double> out;
  out[0] = x[0] + t * mf0 / r_f;
  out[1] = x[1] + t * mf1 / (r_f * cf);
  out[2] = std::atan2(su1, cu1);
  out[3] = continue_from(x[3], std::atan2(sv1, cv1));
  out[4] = continue_from(x[4], std::atan2(s1, c1));
  // The end's trigonometry: the finger's moved coordinate anew, the rest
  // from H (unit to rounding).
  end->cos[0] = mf0 != 0.0 ? std::cos(out[0]) : tx.cos[0];
  end->sin[0] = mf0 != 0.0 ? std::sin(out[0]) : tx.sin[0];
  end->cos[1] = mf1 != 0.0 ? std::cos(out[1]) : tx.cos[1];
  end->sin[1] = mf1 != 0.0 ? std::sin(out[1]) : tx.sin[1];
  end->cos[2] = cu1;
  end->sin[2] = su1;
  end->cos[3] = cv1;
  end->sin[3] = sv1;
  const double norm_psi = std::sqrt(c1 * c1 + s1 * s1);
  end->cos[4] = c1 / norm_psi;
  end->sin[4] = s1 / norm_psi;
  return out;
}

ContactVector<double> ContactFromPoses(const Pose& X_OF, double r_f, const ObjectSurface& object) {
  const Vector3 p_OF = X_OF.translation();
  ContactVector<double> x;
  Vector3 n_O;  // unit direction from the contact toward the finger centre, in O
  if (object.kind == ObjectSurface::Kind::kSphere) {
    n_O = p_OF.normalized();
    SphereCoordinates(n_O, &x[2], &x[3]);
  } else if (object.kind == ObjectSurface::Kind::kEdge) {
    // From the edge's axis (0, s, ρ) to the centre: the outward normal
    // (sin φ, 0, −cos φ).
    n_O = Vector3(p_OF.x(), 0.0, p_OF.z() - object.radius).normalized();
    x[2] = std::atan2(n_O.x(), -n_O.z());
    x[3] = p_OF.y();
  } else {
    n_O = -Vector3::UnitZ();  // the finger is on the −z side of the face
    x[2] = p_OF.x();
    x[3] = p_OF.y();
  }
  // On the finger, the contact is in direction −n from its centre.
  const Vector3 d_F = X_OF.linear().transpose() * (-n_O);
  SphereCoordinates(d_F, &x[0], &x[1]);
  const Matrix3 G_F = X_OF.linear() * SphereChart(r_f, x[0], x[1]).gauss;
  x[4] = ContactAngle(object.Geometry(x[2], x[3]).gauss, G_F);
  return x;
}

ContactVector<double> ContactFromMeasurement(double u_f, double v_f, const Pose& X_Sf, double r_f,
                                             const Pose& X_So, const ObjectSurface& object) {
  // X_SF = X_Sf X_fF with X_fF = [I, (−r_f, 0, 0)] (seed's g_Ff⁻¹).
  Pose X_fF = Pose::Identity();
  X_fF.translation() = Vector3(-r_f, 0.0, 0.0);
  const Pose X_OF = X_So.inverse(Eigen::Isometry) * X_Sf * X_fF;
  const ChartGeometry<double> gf = SphereChart(r_f, u_f, v_f);
  const Vector3 p_O = X_OF * gf.point;  // the measured contact point, in O
  ContactVector<double> x;
  x[0] = u_f;
  x[1] = v_f;
  if (object.kind == ObjectSurface::Kind::kSphere) {
    SphereCoordinates(p_O.normalized(), &x[2], &x[3]);  // u = asin(z/r), v = atan2(y, x)
  } else if (object.kind == ObjectSurface::Kind::kEdge) {
    x[2] = std::atan2(p_O.x(), object.radius - p_O.z());  // about the axis (0, s, ρ)
    x[3] = p_O.y();
  } else {
    x[2] = p_O.x();
    x[3] = p_O.y();
  }
  x[4] = ContactAngle(object.Geometry(x[2], x[3]).gauss, X_OF.linear() * gf.gauss);
  return x;
}

}  // namespace tactus::contact
