// One evaluation of the seed's 25-rule slip controller (config/fuzzy/
// slip_ball.yaml): tactus (exact centroid, seed centroid) side by side with
// fuzzylite (centroid, resolution 100 and 1000). Goal for tactus: <= 1 us.
//
// Inputs cycle over a 21 x 21 grid so that branch prediction and the number
// of fired rules vary as they would in use. The ball's default controller,
// slip_ball_object.yaml (4 inputs, 150 rules: the object's weight and
// compliance added, decisions 57-58), over the same grid with the weight and
// compliance cycling over 3 values each (inside a term, and between two).
#include <array>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "fuzzylite_reference.h"
#include "tactus/fuzzy/engine.h"
#include "tactus/fuzzy/load.h"

namespace {

using namespace tactus::fuzzy;

const Controller& Ball() {
  static const Controller c =
      LoadController(std::string(TACTUS_SOURCE_DIR) + "/config/fuzzy/slip_ball.yaml");
  return c;
}

const Controller& BallObject() {
  static const Controller c =
      LoadController(std::string(TACTUS_SOURCE_DIR) + "/config/fuzzy/slip_ball_object.yaml");
  return c;
}

std::vector<std::array<double, 4>> ObjectGrid(const Controller& c) {
  std::vector<std::array<double, 4>> grid;
  const double weights_n[3] = {2.94, 14.7, 39.2};       // 0.3, 1.5, 4 kg
  const double compliances[3] = {3e-3, 16e-3, 60e-3};  // stiff, between, very soft [m/V]
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      grid.push_back({c.inputs[0].min + (c.inputs[0].max - c.inputs[0].min) * i / 20.0,
                      c.inputs[1].min + (c.inputs[1].max - c.inputs[1].min) * j / 20.0,
                      weights_n[(i + j) % 3], compliances[(i + 2 * j) % 3]});
  return grid;
}

std::vector<std::array<double, 2>> Grid(const Controller& c) {
  std::vector<std::array<double, 2>> grid;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      grid.push_back({c.inputs[0].min + (c.inputs[0].max - c.inputs[0].min) * i / 20.0,
                      c.inputs[1].min + (c.inputs[1].max - c.inputs[1].min) * j / 20.0});
  return grid;
}

// One evaluation per iteration, cycling over the grid.
template <std::size_t N>
void TactusOver(benchmark::State& state, const Controller& c,
                const std::vector<std::array<double, N>>& grid, Defuzzifier d) {
  Workspace ws(c);
  std::size_t k = 0;
  for (auto _ : state) {
    const EvalStatus s = Evaluate(c, grid[k], d, ws);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(ws.outputs[0]);
    k = k + 1 == grid.size() ? 0 : k + 1;
  }
}

template <std::size_t N>
void FuzzyliteOver(benchmark::State& state, const Controller& c,
                   const std::vector<std::array<double, N>>& grid) {
  auto engine = reference::BuildFuzzylite(c, static_cast<int>(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) {
    const double y = reference::EvaluateFuzzylite(*engine, grid[k], 0);
    benchmark::DoNotOptimize(y);
    k = k + 1 == grid.size() ? 0 : k + 1;
  }
}

void BM_Tactus(benchmark::State& state, Defuzzifier d) {
  TactusOver(state, Ball(), Grid(Ball()), d);
}
void BM_Fuzzylite(benchmark::State& state) { FuzzyliteOver(state, Ball(), Grid(Ball())); }
void BM_TactusObject(benchmark::State& state, Defuzzifier d) {
  TactusOver(state, BallObject(), ObjectGrid(BallObject()), d);
}
void BM_FuzzyliteObject(benchmark::State& state) {
  FuzzyliteOver(state, BallObject(), ObjectGrid(BallObject()));
}

BENCHMARK_CAPTURE(BM_Tactus, exact_centroid, Defuzzifier::kExactCentroid);
BENCHMARK_CAPTURE(BM_Tactus, seed_centroid, Defuzzifier::kSeed);
BENCHMARK(BM_Fuzzylite)->Arg(100)->Arg(1000)->ArgName("resolution");
BENCHMARK_CAPTURE(BM_TactusObject, exact_centroid, Defuzzifier::kExactCentroid);
BENCHMARK_CAPTURE(BM_TactusObject, seed_centroid, Defuzzifier::kSeed);
BENCHMARK(BM_FuzzyliteObject)->Arg(100)->Arg(1000)->ArgName("resolution");

}  // namespace

BENCHMARK_MAIN();
