#include "tactus/planning/systems.h"

#include <algorithm>
#include <sstream>

#include "tactus/core/error.h"

namespace tactus::planning {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

double Positive(const std::string& system, const std::map<std::string, double>& params,
                const std::string& key) {
  const auto it = params.find(key);
  if (it == params.end())
    throw InvalidArgument("system " + system + ": parameter " + key + " is missing");
  if (!std::isfinite(it->second) || it->second <= 0.0) {
    std::ostringstream msg;
    msg << "system " << system << ": parameter " << key << " = " << it->second
        << " must be finite and > 0";
    throw InvalidArgument(msg.str());
  }
  return it->second;
}

}  // namespace

std::vector<std::string> SystemNames() { return {"car", "sphere-plane", "sphere-sphere", "cube", "sphere-edge"};
}

std::vector<std::string> SystemParamNames(const std::string& system) {
  if (system == "car") return {"wheelbase_m"};
  if (system == "sphere-plane") return {"finger_radius_m"};
  if (system == "sphere-sphere") return {"object_radius_m", "finger_radius_m"};
  if (system == "cube") return {"half_width_m", "finger_radius_m"};
  if (system == "sphere-edge") return {"edge_radius_m", "finger_radius_m"};
  throw InvalidArgument("unknown system \"" + system + "\"; known: " + Join(SystemNames()));
}

std::unique_ptr<DriftlessSystem> MakeSystem(const std::string& system,
                                            const std::map<std::string, double>& params) {
  const std::vector<std::string> names = SystemParamNames(system);
  for (const auto& [key, value] : params) {
    if (std::find(names.begin(), names.end(), key) == names.end())
      throw InvalidArgument("system " + system + ": unknown parameter " + key +
                            "; known: " + Join(names));
  }
  if (system == "car")
    return std::make_unique<AdDriftlessSystem<KinematicCarModel>>(
        KinematicCarModel{Positive(system, params, "wheelbase_m")});
  if (system == "sphere-plane")
    return std::make_unique<AdDriftlessSystem<SphereOnPlaneModel>>(
        SphereOnPlaneModel{Positive(system, params, "finger_radius_m")});
  if (system == "cube")
    return std::make_unique<AdDriftlessSystem<CubeFaceModel>>(CubeFaceModel{
        Positive(system, params, "half_width_m"), Positive(system, params, "finger_radius_m")});
  if (system == "sphere-edge")
    return std::make_unique<AdDriftlessSystem<SphereOnEdgeModel>>(SphereOnEdgeModel{
        Positive(system, params, "edge_radius_m"), Positive(system, params, "finger_radius_m")});
  return std::make_unique<AdDriftlessSystem<SphereOnSphereModel>>(SphereOnSphereModel{
      Positive(system, params, "object_radius_m"), Positive(system, params, "finger_radius_m")});
}

}  // namespace tactus::planning
