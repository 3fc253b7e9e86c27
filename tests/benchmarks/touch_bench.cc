// The cube's orientation by touch (decision 63): the pad-model contact fit
// of one fingertip (three pad columns loaded, and two, where the squeeze law
// gives the scale) and the Wahba solve over four fingers. Planner-thread
// work, once per plan; the numbers go to docs/benchmarks.md.
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "tactus/haptics/contact_fit.h"
#include "tactus/haptics/load.h"
#include "tactus/planning/face_switch.h"
#include "tactus/sim/pads.h"
#include "tactus/sim/sim_model.h"

namespace {

using namespace tactus;

struct Bench {
  haptics::HapticsConfig h =
      haptics::LoadHapticsConfig(std::string(TACTUS_SOURCE_DIR) + "/config/haptics.yaml");
  sim::SimModel model = sim::LoadSimModel(std::string(TACTUS_SOURCE_DIR) + "/config/testbed.yaml");
  double r_f = model.bench.tip_radius_m[0];
  sim::PadPatch patch{model.pads, r_f};

  // The fingertip pressed by a cube face at latitude u, longitude v [rad].
  haptics::FingertipReading Press(double u, double v, double depth, double force) const {
    const Vector3 n(std::cos(u) * std::cos(v), std::cos(u) * std::sin(v), std::sin(u));
    sim::ObjectGeometry cube;
    cube.shape = sim::ObjectShape::kBox;
    cube.half_extents_m = Vector3::Constant(0.073);
    Matrix3 R;
    R.col(0) = n;
    R.col(1) = n.unitOrthogonal();
    R.col(2) = n.cross(R.col(1));
    cube.X_PO.linear() = R;
    cube.X_PO.translation() = (r_f - depth + 0.073) * n;
    const sim::PadForces f =
        patch.Split(Pose::Identity(), cube, (r_f - 0.5 * depth) * n, force, depth);
    haptics::PadVolts volts{};
    for (std::size_t k = 0; k < 6; ++k) volts[k] = sim::PadVolts(model.pads, f[k]);
    haptics::FingertipReading reading;
    haptics::ReadFingertip(h.fingers[0], volts, &reading);
    return reading;
  }
};

const Bench& B() {
  static const Bench b;
  return b;
}

void BM_FitFlatContactThreeColumns(benchmark::State& state) {
  const haptics::FingertipReading reading = B().Press(0.05, 0.04, 2.5e-3, 13.0);
  for (auto _ : state) {
    const haptics::FlatContactFit fit = haptics::FitFlatContact(B().h.fingers[0], reading, B().r_f);
    benchmark::DoNotOptimize(fit.n_F);
    if (!fit.ok || fit.by_squeeze_law) state.SkipWithError("not the three-column fit");
  }
}
BENCHMARK(BM_FitFlatContactThreeColumns);

void BM_FitFlatContactSqueezeLaw(benchmark::State& state) {
  const haptics::FingertipReading reading = B().Press(0.05, 0.14, 1.5e-3, 6.04);
  for (auto _ : state) {
    const haptics::FlatContactFit fit = haptics::FitFlatContact(B().h.fingers[0], reading, B().r_f);
    benchmark::DoNotOptimize(fit.n_F);
    if (!fit.ok || !fit.by_squeeze_law) state.SkipWithError("not the squeeze-law fit");
  }
}
BENCHMARK(BM_FitFlatContactSqueezeLaw);

void BM_CubeOrientationFromTouch(benchmark::State& state) {
  const planning::CubeGeometry cube(0.073);
  const planning::CubeOrientationOptions options;
  const Matrix3 R = Eigen::AngleAxisd(0.05, Vector3(0.2, 0.1, 1.0).normalized()).matrix();
  std::vector<planning::TouchedFace> touches;
  for (int f = 0; f < 4; ++f) touches.push_back({f, -(R * cube.face(f + 1).normal_out_O)});
  for (auto _ : state) {
    const planning::TouchedOrientation t =
        planning::CubeOrientationFromTouch(cube, Matrix3::Identity(), touches, options);
    benchmark::DoNotOptimize(t.R_PO);
  }
}
BENCHMARK(BM_CubeOrientationFromTouch);

}  // namespace

BENCHMARK_MAIN();
