#include "tactus/contact/contact_kinematics.h"

#include <algorithm>
#include <cmath>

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

ContactVector<double> ContactFromPoses(const Pose& X_OF, double r_f, const ObjectSurface& object) {
  const Vector3 p_OF = X_OF.translation();
  ContactVector<double> x;
  Vector3 n_O;  // unit direction from the contact toward the finger centre, in O
  if (object.kind == ObjectSurface::Kind::kSphere) {
    n_O = p_OF.normalized();
    SphereCoordinates(n_O, &x[2], &x[3]);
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
  } else {
    x[2] = p_O.x();
    x[3] = p_O.y();
  }
  x[4] = ContactAngle(object.Geometry(x[2], x[3]).gauss, X_OF.linear() * gf.gauss);
  return x;
}

}  // namespace tactus::contact
