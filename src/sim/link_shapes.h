#pragma once
// Private: the arm links' collision shapes read from the URDF (docs/sim.md,
// "Link collisions"). Set-up code.

#include <string>
#include <vector>

#include "tactus/sim/sim_model.h"

namespace tactus::sim::internal {

/// Every link of `urdf_file` with a `<collision>`, from `base_link` down:
/// each shape's frame at θ = 0 in the base (station) frame, and the joint
/// (1..6, counting the revolute joints from the base) that moves it. Meshes
/// (read with assimp, relative to the URDF's folder) must be convex: they
/// are the simulator's convex hulls. @throws ConfigError naming the file,
/// the link and what is wrong.
std::vector<LinkCollisionModel> LoadLinkCollisions(const std::string& urdf_file,
                                                   const std::string& base_link);

}  // namespace tactus::sim::internal
