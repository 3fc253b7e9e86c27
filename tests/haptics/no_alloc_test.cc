// The real-time haptics functions must not allocate.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "tactus/core/units.h"
#include "tactus/fuzzy/load.h"
#include "tactus/haptics/contact.h"
#include "tactus/haptics/contact_fit.h"
#include "tactus/haptics/load.h"
#include "tactus/haptics/slip_check.h"

namespace tactus::haptics {
namespace {

TEST(HapticsNoAllocTest, ReadContactAndStepDoNotAllocateWhenConfigured) {
  const HapticsConfig h =
      LoadHapticsConfig(std::string(TACTUS_SOURCE_DIR) + "/config/haptics.yaml");
  SlipCheck check(
      fuzzy::LoadController(std::string(TACTUS_SOURCE_DIR) + "/config/fuzzy/slip_ball.yaml"),
      h.slip_check, h.fingers[0]);
  FingertipReading reading;
  FingertipSample sample;
  sample.X_Sf.translation() = Vector3(0.72, 0.0, 0.2);
  SlipStep step;
  Pose X_SO = Pose::Identity();
  double sum = 0.0;
  std::size_t allocations = 0;
  {
    testing::AllocationCounter counter;
    for (int i = 0; i < 200; ++i) {
      const double v = 0.03 * i;
      const PadVolts volts = {v, 0.5 * v, QuantiseVolts(h.adc, v), 0.0, v * 0.1, std::nan("")};
      ReadFingertip(h.fingers[0], volts, &reading);
      if (reading.in_contact) {
        const ContactPoint c =
            ContactInObject(X_SO, sample.X_Sf, ChartFromCentroid(reading.centroid_m, 0.035), 0.035);
        sum += c.p_O.x();
      }
      sample.pad_volts = volts;
      sample.X_Sf.translation().x() = 0.71 + 0.0001 * i;
      check.Step(sample, &step);
      sum += step.delta_m;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

// The contact fit (planner thread) is allocation-free too, as its header says.
TEST(HapticsNoAllocTest, ContactFitDoesNotAllocate) {
  const HapticsConfig h =
      LoadHapticsConfig(std::string(TACTUS_SOURCE_DIR) + "/config/haptics.yaml");
  FingertipReading reading;
  double sum = 0.0;
  int fitted = 0;
  std::size_t allocations = 0;
  {
    testing::AllocationCounter counter;
    for (int i = 0; i < 50; ++i) {
      const double v = 0.5 + 0.02 * i;  // a contact drifting across the pads
      const PadVolts volts = {v, 0.6 * v, 0.4 * v, 0.9 * v, 0.7 * v, 1.1 * v - 0.02 * i};
      ReadFingertip(h.fingers[0], volts, &reading);
      const FlatContactFit fit = FitFlatContact(h.fingers[0], reading, 0.034925);
      if (fit.ok) {
        ++fitted;
        sum += fit.n_F.x();
      }
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(fitted, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace tactus::haptics
