#include "link_collisions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tactus::sim::internal {
namespace {

// A box in the palm frame: centre, axes (columns), half widths.
struct OrientedBox {
  Vector3 c = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();
  Vector3 e = Vector3::Zero();
};

// Whether two oriented boxes overlap: the separating-axis test on the 15
// axes (Gottschalk's OBBTree; Ericson, Real-Time Collision Detection, 4.4.1).
bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const Matrix3 R = a.R.transpose() * b.R;
  const Vector3 t = a.R.transpose() * (b.c - a.c);
  Matrix3 A = R.cwiseAbs();
  A.array() += 1e-12;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > a.e[i] + b.e.dot(A.row(i))) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > a.e.dot(A.col(j)) + b.e[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = a.e[i1] * A(i2, j) + a.e[i2] * A(i1, j);
      const double rb = b.e[j1] * A(i, j2) + b.e[j2] * A(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

// Whether a sphere and an oriented box overlap.
bool SphereBoxOverlap(const Vector3& p, double r, const OrientedBox& b) {
  const Vector3 local = b.R.transpose() * (p - b.c);
  const Vector3 outside = (local.cwiseAbs() - b.e).cwiseMax(0.0);
  return outside.squaredNorm() < r * r;
}

bool SpheresMeet(const Vector3& p, double r, const Vector3& q, double s) {
  return (p - q).squaredNorm() < (r + s) * (r + s);
}

}  // namespace

double BoundingRadius(dGeomID g) {
  switch (dGeomGetClass(g)) {
    case dSphereClass:
      return dGeomSphereGetRadius(g);
    case dBoxClass: {
      dVector3 l;
      dGeomBoxGetLengths(g, l);
      return 0.5 * std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    }
    case dCylinderClass: {
      dReal r = 0.0, len = 0.0;
      dGeomCylinderGetParams(g, &r, &len);
      return std::hypot(r, 0.5 * len);
    }
    default:
      return std::numeric_limits<double>::infinity();
  }
}

LinkCollisions::LinkCollisions(
    const SimModel& model, const ArmInertia& inertia, dWorldID world,
    const std::array<std::array<dBodyID, kJointsPerArm>, kNumArms>& full_links,
    const std::vector<double>& static_mu, double h)
    : model_(&model), world_(world) {
  const SurfaceMaterial& l = model.link_material;
  const SurfaceMaterial& o = model.object.material;
  const SurfaceMaterial& f = model.finger;
  object_ = MakeSurface(Series(l.stiffness_n_m, o.stiffness_n_m),
                        Series(l.damping_n_s_m, o.damping_n_s_m), std::sqrt(l.mu * o.mu), 0.0, 0.0,
                        h);
  tip_ = MakeSurface(Series(l.stiffness_n_m, f.stiffness_n_m),
                     Series(l.damping_n_s_m, f.damping_n_s_m), std::sqrt(l.mu * f.mu), 0.0, 0.0, h);
  link_ = MakeSurface(0.5 * l.stiffness_n_m, 0.5 * l.damping_n_s_m, l.mu, 0.0, 0.0, h);
  for (const double mu : static_mu)
    static_.push_back(
        MakeSurface(l.stiffness_n_m, l.damping_n_s_m, std::sqrt(l.mu * mu), 0.0, 0.0, h));

  const std::vector<LinkCollisionModel>& shapes = model.link_shapes;
  for (const LinkCollisionModel& lc : shapes)
    for (const LinkShape& sh : lc.shapes) {
      if (sh.kind != LinkShape::Kind::kConvex) continue;
      ConvexData d;
      for (const Vector3& v : sh.vertices) d.points.insert(d.points.end(), {v.x(), v.y(), v.z()});
      for (const auto& t : sh.faces) {
        const Vector3 &a = sh.vertices[static_cast<std::size_t>(t[0])],
                      &b = sh.vertices[static_cast<std::size_t>(t[1])],
                      &c = sh.vertices[static_cast<std::size_t>(t[2])];
        const Vector3 n = (b - a).cross(c - a);
        if (n.norm() < 1e-14) continue;
        const Vector3 u = n.normalized();
        d.planes.insert(d.planes.end(), {u.x(), u.y(), u.z(), u.dot(a)});
        d.polygons.insert(d.polygons.end(), {3u, static_cast<unsigned>(t[0]),
                                             static_cast<unsigned>(t[1]),
                                             static_cast<unsigned>(t[2])});
      }
      convex_.push_back(std::move(d));
    }
  const bool reduced = model.dynamics == ArmDynamics::kReduced;
  for (std::size_t a = 0; a < kNumArms; ++a) {
    const Pose& X_PS = model.bench.X_PS[a];
    if (reduced)
      for (dBodyID& b : bodies_[a]) {
        b = dBodyCreate(world);
        dBodySetKinematic(b);
      }
    std::size_t convex = 0;
    for (std::size_t li = 0; li < shapes.size(); ++li) {
      const LinkCollisionModel& lc = shapes[li];
      for (const LinkShape& sh : lc.shapes) {
        LinkGeom lg;
        lg.link = static_cast<int>(li);
        lg.base = lc.joint == 0;
        switch (sh.kind) {
          case LinkShape::Kind::kConvex: {
            ConvexData& d = convex_[convex++];
            lg.geom = dCreateConvex(nullptr, d.planes.data(),
                                    static_cast<unsigned>(d.planes.size() / 4), d.points.data(),
                                    static_cast<unsigned>(d.points.size() / 3), d.polygons.data());
            Vector3 lo = sh.vertices.front(), hi = lo;
            for (const Vector3& v : sh.vertices) {
              lg.radius = std::max(lg.radius, v.norm());
              lo = lo.cwiseMin(v);
              hi = hi.cwiseMax(v);
            }
            lg.box_centre = 0.5 * (lo + hi);
            lg.box_half = 0.5 * (hi - lo);
            break;
          }
          case LinkShape::Kind::kCylinder:
            lg.geom = dCreateCylinder(nullptr, sh.radius_m, sh.length_m);
            lg.box_half = Vector3(sh.radius_m, sh.radius_m, 0.5 * sh.length_m);
            break;
          case LinkShape::Kind::kBox: {
            const Vector3 w = 2.0 * sh.half_extents_m;
            lg.geom = dCreateBox(nullptr, w.x(), w.y(), w.z());
            lg.box_half = sh.half_extents_m;
            break;
          }
          case LinkShape::Kind::kSphere:
            lg.geom = dCreateSphere(nullptr, sh.radius_m);
            lg.box_half = Vector3::Constant(sh.radius_m);
            break;
        }
        if (sh.kind != LinkShape::Kind::kConvex) lg.radius = BoundingRadius(lg.geom);
        dMatrix3 R;
        if (lg.base) {
          const Pose X_PG = X_PS * sh.X_SoG_S;
          dGeomSetPosition(lg.geom, X_PG.translation().x(), X_PG.translation().y(),
                           X_PG.translation().z());
          ToOde(X_PG.linear(), R);
          dGeomSetRotation(lg.geom, R);
        } else {
          const auto k = static_cast<std::size_t>(lc.joint - 1);
          dGeomSetBody(lg.geom, reduced ? bodies_[a][k] : full_links[a][k]);
          const Vector3 offset = sh.X_SoG_S.translation() - inertia.com0_S[k];
          dGeomSetOffsetPosition(lg.geom, offset.x(), offset.y(), offset.z());
          ToOde(sh.X_SoG_S.linear(), R);
          dGeomSetOffsetRotation(lg.geom, R);
        }
        geoms_[a].push_back(lg);
      }
    }
  }
}

LinkCollisions::~LinkCollisions() {
  // The geoms are in no space, so no space destroys them; the bodies go with the world.
  for (auto& arm_geoms : geoms_)
    for (const LinkGeom& g : arm_geoms) dGeomDestroy(g.geom);
}

void LinkCollisions::Place(int arm, const ArmFrames& f, const JointVector& q_dot) {
  const auto a = static_cast<std::size_t>(arm);
  if (bodies_[a][0] == nullptr) return;  // full mode: the links are the bodies
  const Pose& X_PS = model_->bench.X_PS[a];
  Vector3 w_S = Vector3::Zero();
  for (std::size_t k = 0; k < kJointsPerArm; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    w_S += f.w_S[k] * q_dot[i];
    // v of the link's centre: Σ_{j ≤ k} ω_j q̇_j × (c_k − p_j).
    Vector3 v_S = Vector3::Zero();
    for (std::size_t j = 0; j <= k; ++j)
      v_S += q_dot[static_cast<Eigen::Index>(j)] * f.w_S[j].cross(f.com_S[k] - f.p_S[j]);
    const Vector3 c = X_PS * f.com_S[k];
    const Vector3 v = X_PS.linear() * v_S, w = X_PS.linear() * w_S;
    dBodyID b = bodies_[a][k];
    dBodySetPosition(b, c.x(), c.y(), c.z());
    dMatrix3 R;
    ToOde(X_PS.linear() * f.R_S[k], R);
    dBodySetRotation(b, R);
    dBodySetLinearVel(b, v.x(), v.y(), v.z());
    dBodySetAngularVel(b, w.x(), w.y(), w.z());
    // Disabled, a link body costs the step nothing; a contact joint with a
    // dynamic body pulls it into that body's island (ODE enables it there).
    dBodyDisable(b);
  }
}

// The broad phase: bounding spheres, then the links' boxes (sphere–box against
// the object and tips, box–box between links). ODE's space would recompute
// every convex hull's box each step and would hand on every pair of the four
// arms' long links whose boxes overlap to the costly convex–convex test.
void LinkCollisions::Collide(const LinkTargets& t, dJointGroupID group,
                             GroundTruth* truth) noexcept {
  for (auto& arm_geoms : geoms_)
    for (LinkGeom& l : arm_geoms) {
      l.p = ToVector(dGeomGetPosition(l.geom));
      l.R = FromOde(dGeomGetRotation(l.geom));
      l.c = l.p + l.R * l.box_centre;
    }
  const Vector3 p_object = ToVector(dGeomGetPosition(t.object));
  for (std::size_t a = 0; a < kNumArms; ++a) {
    const int arm = static_cast<int>(a);
    for (const LinkGeom& l : geoms_[a]) {
      const OrientedBox box{l.c, l.R, l.box_half};
      if (SpheresMeet(l.p, l.radius, p_object, t.object_radius) &&
          SphereBoxOverlap(p_object, t.object_radius, box))
        Touch(arm, l, t.object, Other{LinkContactWith::kObject}, object_, group, truth);
      if (!l.base)
        for (const LinkTargets::Static& st : t.statics) {
          const bool hit = st.plane ? l.p.z() < l.radius
                                    : SpheresMeet(l.p, l.radius, ToVector(dGeomGetPosition(st.geom)),
                                           st.radius);
          if (!hit) continue;
          const Other other = st.index == 0   ? Other{LinkContactWith::kSupport}
                              : st.index == 1 ? Other{LinkContactWith::kPlatform}
                                              : Other{LinkContactWith::kFixture, -1, st.index - 2};
          Touch(arm, l, st.geom, other, static_[static_cast<std::size_t>(st.index)], group, truth);
        }
      for (std::size_t b = 0; b < kNumArms; ++b) {
        if (b == a) continue;  // an arm's own links and tip: adjacent links overlap at joints
        const Vector3 p_tip = ToVector(dGeomGetPosition(t.tips[b]));
        if (SpheresMeet(l.p, l.radius, p_tip, t.tip_radius) && SphereBoxOverlap(p_tip, t.tip_radius, box))
          Touch(arm, l, t.tips[b], Other{LinkContactWith::kTip, static_cast<int>(b)}, tip_, group,
               truth);
        if (b < a) continue;
        for (const LinkGeom& m : geoms_[b]) {
          if (l.base && m.base) continue;
          if (SpheresMeet(l.p, l.radius, m.p, m.radius) && BoxesOverlap(box, {m.c, m.R, m.box_half}))
            Touch(arm, l, m.geom, Other{LinkContactWith::kLink, static_cast<int>(b), m.link}, link_,
                 group, truth);
        }
      }
    }
  }
}

// A link near something: every contact is recorded, and a contact joint is
// made where one side is dynamic (reduced mode's kinematic links push the
// object and the tips, and feel nothing; full mode's links are pushed back).
// A kinematic or static link in a static surface or another kinematic link is
// recorded only.
void LinkCollisions::Touch(int arm, const LinkGeom& l, dGeomID other_geom, const Other& other,
                          const PairSurface& surface, dJointGroupID group,
                          GroundTruth* truth) noexcept {
  const int max_n =
      std::min(model_->ode.max_contacts_per_pair, static_cast<int>(buffer_.size()));
  const int n = dCollide(l.geom, other_geom, max_n, &buffer_[0].geom, sizeof(dContact));
  if (n <= 0) return;
  dBodyID b1 = dGeomGetBody(l.geom);
  dBodyID b2 = dGeomGetBody(other_geom);
  const bool dynamic = (b1 != nullptr && !dBodyIsKinematic(b1)) ||
                       (b2 != nullptr && !dBodyIsKinematic(b2));
  for (int i = 0; i < n; ++i) {
    dContact& c = buffer_[static_cast<std::size_t>(i)];
    Record(arm, l.link, other, c.geom, truth);
    if (!dynamic) continue;
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    c.surface.mu = surface.mu;
    c.surface.soft_erp = surface.erp;
    c.surface.soft_cfm = surface.cfm;
    dJointID j = dJointCreateContact(world_, group, &c);
    dJointAttach(j, b1, b2);
  }
}

// One pair's contact this sample, the deepest point kept.
void LinkCollisions::Record(int arm, int link, const Other& other, const dContactGeom& c,
                            GroundTruth* truth) noexcept {
  LinkContactTruth r;
  r.arm = arm;
  r.link = link;
  r.with = other.with;
  r.other_arm = other.arm;
  r.other = other.index;
  r.depth_m = c.depth;
  r.p_P = ToVector(c.pos);
  const int stored = std::min(truth->link_contact_count, kMaxLinkContacts);
  for (int i = 0; i < stored; ++i) {
    LinkContactTruth& e = truth->link_contacts[static_cast<std::size_t>(i)];
    if (e.arm == r.arm && e.link == r.link && e.with == r.with && e.other_arm == r.other_arm &&
        e.other == r.other) {
      if (r.depth_m > e.depth_m) e = r;
      return;
    }
  }
  if (truth->link_contact_count < kMaxLinkContacts)
    truth->link_contacts[static_cast<std::size_t>(truth->link_contact_count)] = r;
  ++truth->link_contact_count;
}

}  // namespace tactus::sim::internal
