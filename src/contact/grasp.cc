#include "tactus/contact/grasp.h"

#include <cmath>
#include <cstring>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "tactus/core/se3.h"

namespace tactus::contact {

WrenchBasis Basis(FingerModel model) {
  // Columns pick components of [f_x f_y f_z τ_x τ_y τ_z] in the contact frame.
  static constexpr int kFpc[] = {2};
  static constexpr int kPcwf[] = {0, 1, 2};
  static constexpr int kSf[] = {0, 1, 2, 5};
  static constexpr int kCf[] = {0, 1, 2, 3, 4, 5};
  const int* rows = kCf;
  int m = 6;
  switch (model) {
    case FingerModel::kFrictionlessPoint:
      rows = kFpc;
      m = 1;
      break;
    case FingerModel::kPointWithFriction:
      rows = kPcwf;
      m = 3;
      break;
    case FingerModel::kSoftFinger:
      rows = kSf;
      m = 4;
      break;
    case FingerModel::kCompliantFinger:
      break;
  }
  WrenchBasis B = WrenchBasis::Zero(6, m);
  for (int j = 0; j < m; ++j) B(rows[j], j) = 1.0;
  return B;
}

int BasisSize(FingerModel model) { return static_cast<int>(Basis(model).cols()); }

const char* FingerModelName(FingerModel model) {
  switch (model) {
    case FingerModel::kFrictionlessPoint:
      return "FPC";
    case FingerModel::kPointWithFriction:
      return "PCwF";
    case FingerModel::kSoftFinger:
      return "SF";
    case FingerModel::kCompliantFinger:
      return "CF";
  }
  return "?";
}

bool ParseFingerModel(const char* name, FingerModel* model) {
  for (FingerModel m : {FingerModel::kFrictionlessPoint, FingerModel::kPointWithFriction,
                        FingerModel::kSoftFinger, FingerModel::kCompliantFinger}) {
    if (std::strcmp(name, FingerModelName(m)) == 0) {
      *model = m;
      return true;
    }
  }
  return false;
}

WrenchBasis ContactMap(const Pose& X_OC, FingerModel model) {
  // Wrenches transform with the transpose of the inverse adjoint: F_O = Ad_{X_OC}⁻ᵀ F_C.
  return AdjointInverse(X_OC).transpose() * Basis(model);
}

GraspMap GraspMatrix(const Pose* X_OC, const FingerModel* models, int count) {
  int cols = 0;
  for (int i = 0; i < count; ++i) cols += BasisSize(models[i]);
  GraspMap G(6, cols);
  int c = 0;
  for (int i = 0; i < count; ++i) {
    const WrenchBasis Gi = ContactMap(X_OC[i], models[i]);
    G.middleCols(c, Gi.cols()) = Gi;
    c += static_cast<int>(Gi.cols());
  }
  return G;
}

Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> FingerJacobian(const Pose& X_SC,
                                                                 const Jacobian6& J_spatial,
                                                                 FingerModel model) {
  return Basis(model).transpose() * (AdjointInverse(X_SC) * J_spatial);
}

JointRates ModifiedConstraintRates(const Jacobian6& J_spatial, const Pose& X_PS, const Twist& V_PO,
                                   const Pose& X_Slf, const Twist& xi, double min_abs_det) {
  JointRates out;
  const Eigen::PartialPivLU<Jacobian6> lu(J_spatial);
  if (!(std::abs(lu.determinant()) > min_abs_det)) {
    out.status = RateStatus::kSingular;
    return out;
  }
  const Twist rhs = AdjointInverse(X_PS) * V_PO + Adjoint(X_Slf) * xi;
  out.qdot = lu.solve(rhs);
  return out;
}

JointRates FixedContactRates(const Jacobian6& J_spatial, const Pose& X_PS, const Pose& X_SC,
                             const Twist& V_PO, FingerModel model, bool hold_theta6,
                             bool no_rolling) {
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 7, 6>;
  using Rhs = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1>;
  // No rolling: the tangential rotations ω_x, ω_y (twist rows 3, 4) join the
  // model's rows; PCwF + them = {0,1,2,3,4}, SF + them = all six (CF's).
  const FingerModel rows_model =
      no_rolling && model == FingerModel::kSoftFinger ? FingerModel::kCompliantFinger : model;
  const WrenchBasis B = Basis(rows_model);
  const int m_model = static_cast<int>(B.cols());
  const bool extra = no_rolling && rows_model == FingerModel::kPointWithFriction;
  const int m = m_model + (extra ? 2 : 0);
  const bool hold = hold_theta6 && m < 6;
  const int n = m + (hold ? 1 : 0);
  Rows A(n, 6);
  Rhs b(n);
  const Jacobian6 J_C = AdjointInverse(X_SC) * J_spatial;
  // V^b of the object-fixed contact frame: Ad_{X_PC}⁻¹ V^s_PO, X_PC = X_PS X_SC.
  const Twist V_C = AdjointInverse(X_PS * X_SC) * V_PO;
  A.topRows(m_model) = B.transpose() * J_C;
  b.head(m_model) = B.transpose() * V_C;
  if (extra) {
    A.middleRows(m_model, 2) = J_C.middleRows(3, 2);
    b.segment(m_model, 2) = V_C.segment(3, 2);
  }
  if (hold) {
    A.row(m).setZero();
    A(m, 5) = 1.0;
    b[m] = 0.0;
  }
  // Least-norm solution θ̇ = Aᵀ (A Aᵀ)⁻¹ b. A Aᵀ is at most 7 × 7 and its
  // bounded-size LDLᵀ stays on the stack; a vanishing pivot means lost rank.
  using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 7, 7>;
  JointRates out;
  const Gram AAt = A * A.transpose();
  const Eigen::LDLT<Gram> ldlt(AAt);
  const double scale = AAt.diagonal().cwiseAbs().maxCoeff();
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().cwiseAbs().minCoeff() > 1e-12 * scale)) {
    out.status = RateStatus::kSingular;
    return out;
  }
  const Rhs y = ldlt.solve(b);
  out.qdot = A.transpose() * y;
  return out;
}

}  // namespace tactus::contact
