#pragma once
// Private: ODE handles with deleters, library lifetime, and the routing of
// ODE's process-wide message handler to the bench that is calling ODE.

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cstdarg>
#include <memory>

#include "tactus/core/types.h"

namespace tactus::sim::internal {

struct WorldDeleter {
  void operator()(dxWorld* w) const noexcept { dWorldDestroy(w); }
};
struct SpaceDeleter {
  void operator()(dxSpace* s) const noexcept { dSpaceDestroy(s); }
};
struct JointGroupDeleter {
  void operator()(dxJointGroup* g) const noexcept { dJointGroupDestroy(g); }
};
using WorldPtr = std::unique_ptr<dxWorld, WorldDeleter>;
using SpacePtr = std::unique_ptr<dxSpace, SpaceDeleter>;
using JointGroupPtr = std::unique_ptr<dxJointGroup, JointGroupDeleter>;

/// Contact parameters of a pair, already in ODE's terms for the step size.
struct PairSurface {
  double mu = 0.0;
  double erp = 0.0;
  double cfm = 0.0;
  double stiffness = 0.0;
  double damping = 0.0;
  double spin = 0.0;
  double rolling = 0.0;
};

/// Two springs (or dampers) in series; one side ≤ 0 (none) leaves the other.
inline double Series(double a, double b) {
  return (a > 0.0 && b > 0.0) ? a * b / (a + b) : std::max(a, b);
}

/// ODE's soft contact as a spring–damper (ODE manual, "ERP and CFM"):
/// ERP = h k / (h k + c), CFM = 1 / (h k + c).
inline PairSurface MakeSurface(double k, double c, double mu, double spin, double rolling,
                               double h) {
  return PairSurface{.mu = mu,
                     .erp = h * k / (h * k + c),
                     .cfm = 1.0 / (h * k + c),
                     .stiffness = k,
                     .damping = c,
                     .spin = spin,
                     .rolling = rolling};
}

inline Vector3 ToVector(const dReal* v) { return Vector3(v[0], v[1], v[2]); }

inline void ToOde(const Matrix3& R, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = R(i, j);
    out[4 * i + 3] = 0.0;
  }
}

inline Matrix3 FromOde(const dReal* R) {
  Matrix3 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = R[4 * i + j];
  return M;
}

/// ODE warnings seen while this log was active on the calling thread.
struct OdeMessageLog {
  int count = 0;
  std::array<char, 256> last{};
};

/// dInitODE2/dCloseODE pair (ODE counts them) and the message handler.
class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

/// While alive, ODE messages on this thread go to `log` (ODE's handler has
/// no user pointer, so the routing is a thread-local: the one global the C
/// API forces on us). Nests.
class ScopedOdeMessageLog {
 public:
  explicit ScopedOdeMessageLog(OdeMessageLog* log) noexcept;
  ~ScopedOdeMessageLog();
  ScopedOdeMessageLog(const ScopedOdeMessageLog&) = delete;
  ScopedOdeMessageLog& operator=(const ScopedOdeMessageLog&) = delete;

 private:
  OdeMessageLog* previous_;
};

}  // namespace tactus::sim::internal
