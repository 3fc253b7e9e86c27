#pragma once
/// @file
/// Paden–Kahan subproblems (MLS §3.2.2; seed 3.6.2, 5.11) for zero-pitch
/// twists with unit axis ω through point r. Allocation-free, never throw;
/// "no solution" and "angle undefined" are reported, never NaN.

#include <array>

#include "tactus/core/types.h"

namespace tactus::kinematics::pk {

/// a wrapped into (−π, π], exactly as std::remainder(a, 2π) (with −π sent to
/// π); one exact addition for |a| ≤ 3π, the range of sums of two angles.
double WrapPi(double a);

/// Subproblem 1: θ with e^{ξ̂θ} p = q.
struct Sp1Result {
  double theta = 0.0;
  double cos_theta = 1.0;  ///< cos θ and sin θ, exact from the construction
  double sin_theta = 0.0;  ///< (saves the caller a sincos)
  /// p or q lies on the axis (within `tol`), so every θ works; theta is 0.
  bool degenerate = false;
};
Sp1Result Subproblem1(const Vector3& w, const Vector3& r, const Vector3& p, const Vector3& q,
                      double tol = 1e-12);

/// Subproblem 2: (θ1, θ2) with e^{ξ̂1θ1} e^{ξ̂2θ2} p = q, axes ω1 and ω2
/// intersecting at r. Up to two solutions (the ± of γ).
struct Sp2Result {
  int count = 0;                                 ///< 0, 1 (tangent) or 2
  std::array<std::array<double, 2>, 2> theta{};  ///< theta[k] = {θ1, θ2}
  std::array<std::array<double, 2>, 2> cos_theta{};
  std::array<std::array<double, 2>, 2> sin_theta{};
  /// The intermediate point c = e^{ξ̂2θ2} p = e^{−ξ̂1θ1} q of solution k.
  std::array<Vector3, 2> c{Vector3::Zero(), Vector3::Zero()};
  /// θ1 undefined for solution k (the intermediate point lies on axis 1);
  /// theta[k][0] is then `theta1_if_degenerate`.
  std::array<bool, 2> degenerate1{false, false};
};
Sp2Result Subproblem2(const Vector3& w1, const Vector3& w2, const Vector3& r, const Vector3& p,
                      const Vector3& q, double theta1_if_degenerate = 0.0, double tol = 1e-12);

/// Subproblem 2 in two steps, for a caller that keeps some solutions only and
/// can choose them from c (a branch indicator, say): count and the points c
/// (angles not solved), ...
Sp2Result Subproblem2Points(const Vector3& w1, const Vector3& w2, const Vector3& r,
                            const Vector3& p, const Vector3& q, double tol = 1e-12);
/// ... then the angles of solution k (0 or 1) of `sol` from Subproblem2Points
/// with the same arguments, exactly as Subproblem2 gives them.
void Subproblem2Angles(const Vector3& w1, const Vector3& w2, const Vector3& r, const Vector3& p,
                       const Vector3& q, int k, Sp2Result* sol, double theta1_if_degenerate = 0.0,
                       double tol = 1e-12);

/// Subproblem 3: θ with ‖e^{ξ̂θ} p − q‖ = δ. Up to two solutions.
struct Sp3Result {
  int count = 0;                  ///< 0, 1 (tangent) or 2
  std::array<double, 2> theta{};  ///< in (−π, π]
  std::array<double, 2> cos_theta{};
  std::array<double, 2> sin_theta{};
};
Sp3Result Subproblem3(const Vector3& w, const Vector3& r, const Vector3& p, const Vector3& q,
                      double delta, double tol = 1e-12);

}  // namespace tactus::kinematics::pk
