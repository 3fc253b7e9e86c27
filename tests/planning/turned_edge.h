#pragma once
/// @file
/// The edge-rolling set-up that manipulation_test.cc and
/// manipulation_bench.cc share (decision 56): finger 4 on the vertical edge
/// of the cube turned 45° (its centre 4.066 in from the edge, seed C.1), the
/// tip on the edges' bisector and squeezed 2 mm; then the cube turned about
/// the vertical through its centre, carrying the finger with it.

#include <Eigen/Geometry>

#include "tactus/contact/contact_kinematics.h"
#include "tactus/core/se3.h"
#include "tactus/core/units.h"
#include "tactus/planning/manipulation.h"

namespace tactus::planning::testing {

struct TurnedEdge {
  Pose X_PE0 = Pose::Identity();  ///< the edge frame before the turn: x across, y up, z in
  contact::ObjectSurface edge;
  ContactCoords x0 = ContactCoords::Zero();  ///< the home contact: on the bisector, ψ = −1
  double squeeze_m = 0.002;
  Pose X_PF_home = Pose::Identity();  ///< the finger centre there
  Pose turn = Pose::Identity();       ///< the cube's turn about the vertical through its centre
  Grasp grasp;  ///< the turned edge and the squeeze; no contacts yet
};

/// `edge_radius_m`: the planner's rounding (manipulation.yaml); `r_f` the
/// tip's radius; `turn_rad` about palm z.
inline TurnedEdge FingerFourOnTurnedEdge(double edge_radius_m, double r_f, double turn_rad) {
  TurnedEdge e;
  const Vector3 centre = units::InchesToMetres(1.0) * Vector3(47, 47, 12.6);
  e.X_PE0.linear().col(0) = Vector3::UnitY();
  e.X_PE0.linear().col(1) = Vector3::UnitZ();
  e.X_PE0.linear().col(2) = Vector3::UnitX();
  e.X_PE0.translation() = centre - units::InchesToMetres(4.066) * Vector3::UnitX();
  e.edge = contact::ObjectSurface::Edge(edge_radius_m);
  e.x0[4] = -1.0;  // ψ: the hinge takes both inputs
  e.X_PF_home = e.X_PE0 * FingerCentreInObject(e.x0, r_f, e.edge, e.squeeze_m);
  e.turn.linear() = Eigen::AngleAxisd(turn_rad, Vector3::UnitZ()).toRotationMatrix();
  e.turn.translation() = centre - e.turn.linear() * centre;
  e.grasp.object = e.edge;
  e.grasp.X_PO = e.turn * e.X_PE0;
  e.grasp.squeeze_m = e.squeeze_m;
  return e;
}

}  // namespace tactus::planning::testing
