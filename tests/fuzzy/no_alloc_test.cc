// Evaluation must not allocate: checked with a counting global operator new.
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "tactus/core/units.h"
#include "tactus/fuzzy/engine.h"
#include "tactus/fuzzy/load.h"

namespace tactus::fuzzy {
namespace {

TEST(FuzzyNoAllocTest, CounterSeesAllocationsWhenTheyHappen) {
  // The counter must be able to fail: an allocation is counted.
  testing::AllocationCounter counter;
  std::vector<double> v(100, 1.0);
  EXPECT_GE(counter.count(), 1u);
  EXPECT_EQ(v[99], 1.0);
}

TEST(FuzzyNoAllocTest, EvaluateDoesNotAllocateWhenWorkspaceBuilt) {
  for (const char* file :
       {"slip_ball.yaml", "slip_cube.yaml", "slip_ball_depth.yaml", "slip_cube_depth.yaml"}) {
    const Controller c = LoadController(std::string(TACTUS_SOURCE_DIR) + "/config/fuzzy/" + file);
    Workspace ws(c);
    double sum = 0.0;
    std::size_t allocations = 0;
    {
      testing::AllocationCounter counter;
      for (int i = 0; i <= 40; ++i) {
        for (int j = 0; j <= 40; ++j) {
          // Beyond the ranges too, to take the clamping paths.
          const double in[2] = {-1.0 + 7.0 * i / 40.0,
                                units::InchesToMetres(27.0 + 5.0 * j / 40.0)};
          for (const Defuzzifier d : {Defuzzifier::kExactCentroid, Defuzzifier::kSeed}) {
            if (Evaluate(c, in, d, ws) == EvalStatus::kOk) sum += ws.outputs[0];
          }
        }
      }
      const double bad[2] = {std::nan(""), 0.0};
      sum += Evaluate(c, bad, Defuzzifier::kExactCentroid, ws) == EvalStatus::kInvalidInput ? 1.0
                                                                                            : 0.0;
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0u) << file;
    EXPECT_TRUE(std::isfinite(sum));
  }
}

// The controllers with the object's weight (and compliance) as inputs.
TEST(FuzzyNoAllocTest, TheObjectControllersDoNotAllocateEither) {
  for (const char* file : {"slip_ball_weight.yaml", "slip_ball_object.yaml"}) {
    const Controller c =
        LoadController(std::string(TACTUS_SOURCE_DIR) + "/config/fuzzy/" + file);
    Workspace ws(c);
    double sum = 0.0;
    std::size_t allocations = 0;
    {
      testing::AllocationCounter counter;
      for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j)
          for (int k = 0; k <= 4; ++k)
            for (int m = 0; m <= 4; ++m) {
              const double in[4] = {-1.0 + 7.0 * i / 20.0,
                                    units::InchesToMetres(27.0 + 5.0 * j / 20.0), 12.0 * k,
                                    0.01 * m};
              for (const Defuzzifier d : {Defuzzifier::kExactCentroid, Defuzzifier::kSeed})
                if (Evaluate(c, std::span<const double>(in, c.inputs.size()), d, ws) ==
                    EvalStatus::kOk)
                  sum += ws.outputs[0];
            }
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0u) << file;
    EXPECT_TRUE(std::isfinite(sum)) << file;
  }
}

}  // namespace
}  // namespace tactus::fuzzy
