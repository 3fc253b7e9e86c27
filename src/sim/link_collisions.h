#pragma once
// Private: the arm links' collisions (docs/sim.md, "Link collisions"): their
// ODE geoms, reduced mode's kinematic link bodies, the links' own broad
// phase and the contacts it finds, recorded in the ground truth. Set up at
// construction; Place and Collide are real-time safe.

#include <ode/ode.h>

#include <array>
#include <vector>

#include "arm_model.h"
#include "ode_support.h"
#include "tactus/sim/sim_bench.h"
#include "tactus/sim/sim_model.h"

namespace tactus::sim::internal {

/// The bounding radius of a primitive geom about its position (a plane or a
/// convex: infinite).
double BoundingRadius(dGeomID g);

/// What a link may touch besides the other links, each with the radius of a
/// sphere about its position that holds it. Geoms stay the bench's.
struct LinkTargets {
  struct Static {
    dGeomID geom = nullptr;
    double radius = 0.0;
    bool plane = false;  ///< the platform: z < radius is near
    int index = 0;       ///< 0 the support, 1 the platform, 2 + i fixture i
  };
  dGeomID object = nullptr;
  double object_radius = 0.0;
  std::array<dGeomID, kNumArms> tips{};
  double tip_radius = 0.0;
  std::vector<Static> statics;
};

class LinkCollisions {
 public:
  /// Every arm's link shapes as geoms in no ODE space (Collide is their broad
  /// phase): the base's static at its station; a moving link's on its body —
  /// `full_links[a]` in full mode, else a kinematic body of its own that
  /// Place moves. Both kinds of body have station axes at θ = 0 and sit at
  /// the link's centre of mass. `static_mu` per LinkTargets::Static index;
  /// `h` the ODE step.
  LinkCollisions(const SimModel& model, const ArmInertia& inertia, dWorldID world,
                 const std::array<std::array<dBodyID, kJointsPerArm>, kNumArms>& full_links,
                 const std::vector<double>& static_mu, double h);
  ~LinkCollisions();
  LinkCollisions(const LinkCollisions&) = delete;
  LinkCollisions& operator=(const LinkCollisions&) = delete;

  /// Reduced mode: arm a's link bodies at their poses in `frames`, moving at
  /// `q_dot` (as the tip's mount); nothing in full mode.
  void Place(int arm, const ArmFrames& frames, const JointVector& q_dot);

  /// One collision pass: contacts of every link with the object, the static
  /// surfaces (links of the base excepted), the other arms' tips and links.
  /// Each is recorded in `truth` (one per pair, the deepest), and a contact
  /// joint is made in `group` where one side is dynamic.
  void Collide(const LinkTargets& targets, dJointGroupID group, GroundTruth* truth) noexcept;

 private:
  // One geom of one link of one arm, with its bounds in the geom's frame and
  // where they were at the last pass.
  struct LinkGeom {
    dGeomID geom = nullptr;
    int link = 0;       // index into SimModel::link_shapes
    bool base = false;  // the arm's fixed base (static)
    double radius = 0.0;
    Vector3 box_centre = Vector3::Zero(), box_half = Vector3::Zero();
    Vector3 p = Vector3::Zero();  // last pass: position, box axes and centre
    Matrix3 R = Matrix3::Identity();
    Vector3 c = Vector3::Zero();
  };
  // What the other side of a contact is.
  struct Other {
    LinkContactWith with = LinkContactWith::kObject;
    int arm = -1;    // kTip, kLink
    int index = -1;  // kLink: the link; kFixture: the fixture; statics: the Static index
  };
  // One convex shape in ODE's layout (ODE keeps the pointers).
  struct ConvexData {
    std::vector<dReal> planes;  // (n, d) per face, n outward
    std::vector<dReal> points;
    std::vector<unsigned> polygons;  // 3, i0, i1, i2 per face
  };

  void Touch(int arm, const LinkGeom& l, dGeomID other_geom, const Other& other,
            const PairSurface& surface, dJointGroupID group, GroundTruth* truth) noexcept;
  static void Record(int arm, int link, const Other& other, const dContactGeom& c,
                     GroundTruth* truth) noexcept;

  const SimModel* model_;
  dWorldID world_;
  std::vector<ConvexData> convex_;
  std::array<std::vector<LinkGeom>, kNumArms> geoms_;
  std::array<std::array<dBodyID, kJointsPerArm>, kNumArms> bodies_{};  // reduced mode
  PairSurface object_, tip_, link_;
  std::vector<PairSurface> static_;
  std::array<dContact, 8> buffer_{};
};

}  // namespace tactus::sim::internal
