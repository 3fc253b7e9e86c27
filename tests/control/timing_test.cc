#include "tactus/control/timing.h"

#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "alloc_counter.h"

namespace tactus::control {
namespace {

TEST(DurationHistogramTest, QuantilesAreWithinTheBucketResolution) {
  DurationHistogram h;
  std::mt19937 rng(7);
  std::vector<std::int64_t> samples;
  std::lognormal_distribution<double> d(10.0, 1.0);  // ~ 22 µs median
  for (int i = 0; i < 100000; ++i) {
    const auto ns = static_cast<std::int64_t>(d(rng));
    samples.push_back(ns);
    h.Record(ns);
  }
  std::sort(samples.begin(), samples.end());
  for (double q : {0.5, 0.9, 0.99, 0.999}) {
    const auto idx = static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1));
    const double exact = static_cast<double>(samples[idx]);
    const double got = static_cast<double>(h.Quantile(q));
    EXPECT_GE(got, exact * 0.999) << q;        // upper bucket edge: never optimistic
    EXPECT_LE(got, exact * 1.07 + 70.0) << q;  // ≤ 1/16 octave above
  }
  EXPECT_EQ(h.max_ns(), samples.back());
  EXPECT_EQ(h.Quantile(1.0), samples.back());
  EXPECT_EQ(h.count(), 100000u);
}

TEST(DurationHistogramTest, HandlesTheExtremesAndMerges) {
  DurationHistogram a, b;
  a.Record(-5);             // clock went backwards: counted as 0
  a.Record(5'000'000'000);  // 5 s: overflow bucket, max exact
  b.Record(1500);
  a.Merge(b);
  EXPECT_EQ(a.count(), 3u);
  EXPECT_EQ(a.max_ns(), 5'000'000'000);
  EXPECT_EQ(a.Quantile(1.0), 5'000'000'000);
  EXPECT_LE(a.Quantile(0.0), 62);
}

// The bins a report draws: every sample lands in the bin whose edges hold it,
// the edges rise without gaps, and the counts add up to the samples.
TEST(DurationHistogramTest, BinEdgesHoldTheSamplesCountedInThem) {
  using H = DurationHistogram;
  EXPECT_EQ(H::BinLowerEdgeNs(0), 0.0);
  for (int b = 0; b < H::kNumBins; ++b)
    ASSERT_LT(H::BinLowerEdgeNs(b), H::BinLowerEdgeNs(b + 1)) << b;
  EXPECT_GT(H::BinLowerEdgeNs(H::kNumBins), 1e9);  // the bins reach past 1 s
  std::mt19937_64 rng(11);
  std::lognormal_distribution<double> d(9.0, 2.5);
  H all;
  for (int i = 0; i < 2000; ++i) {
    const auto ns = static_cast<std::int64_t>(d(rng)) + (i % 7 == 0 ? 62 : 0);
    H one;
    one.Record(ns);
    all.Record(ns);
    int hit = -1;
    for (int b = 0; b <= H::kNumBins; ++b)
      if (one.bin_count(b) == 1) hit = b;
    ASSERT_GE(hit, 0) << ns;
    const double x = static_cast<double>(ns);
    if (hit == H::kNumBins) {
      EXPECT_GE(x, H::BinLowerEdgeNs(H::kNumBins)) << ns;
    } else {
      EXPECT_GE(x, H::BinLowerEdgeNs(hit)) << ns << " in bin " << hit;
      EXPECT_LT(x, H::BinLowerEdgeNs(hit + 1)) << ns << " in bin " << hit;
    }
  }
  std::uint64_t total = 0;
  for (int b = 0; b <= H::kNumBins; ++b) total += all.bin_count(b);
  EXPECT_EQ(total, all.count());
  // Edges exactly on a boundary: 62.5 ns ends bin 0, 1 µs starts the octaves.
  H edge;
  edge.Record(62);
  edge.Record(63);
  edge.Record(1000);
  EXPECT_EQ(edge.bin_count(0), 1u);
  EXPECT_EQ(edge.bin_count(1), 1u);
  EXPECT_EQ(edge.bin_count(16), 1u);
  EXPECT_EQ(H::BinLowerEdgeNs(16), 1000.0);
}

TEST(DurationHistogramTest, RecordDoesNotAllocate) {
  DurationHistogram h;
  tactus::testing::AllocationCounter counter;
  for (int i = 0; i < 10000; ++i) h.Record(i * 997);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(PeriodicTimerTest, KeepsThePeriodAndCountsOverruns) {
  // 50 ticks on time. A loaded machine (ctest -j2 beside a simulation) can preempt this
  // thread for three periods in a row, which the hold policy rightly calls a storm: such an
  // attempt is not this test's subject, so it gets up to three.
  std::optional<PeriodicTimer> held_timer;
  bool on_time = false;
  for (int attempt = 0; attempt < 3 && !on_time; ++attempt) {
    held_timer.emplace(2'000'000, OverrunPolicy{.hold_after = 3});  // 2 ms
    held_timer->Start();
    on_time = true;
    for (int i = 0; i < 50 && on_time; ++i) {
      on_time = held_timer->Wait();
      held_timer->BeginTick();
    }
  }
  ASSERT_TRUE(on_time) << "three attempts of 50 ticks each held for overruns";
  PeriodicTimer& timer = *held_timer;
  const LoopSummary s = Summarize(timer.stats());
  EXPECT_EQ(s.ticks, 50u);
  // 50 periods of 2 ms: the loop did not drift (median period within the
  // host's jitter; the bound is loose for shared CI machines).
  EXPECT_NEAR(static_cast<double>(timer.stats().period.Quantile(0.5)), 2e6, 1e6);
  // Ticks that each take longer than the period trip the hold policy: each 5 ms tick on the
  // 2 ms period misses two deadlines (one skipped), so the second holds.
  bool held = false;
  for (int i = 0; i < 3 && !held; ++i) {
    timespec ts{0, 5'000'000};
    nanosleep(&ts, nullptr);
    held = !timer.Wait();
    timer.BeginTick();
  }
  EXPECT_TRUE(held);
  EXPECT_GE(timer.stats().overruns, 2u);
  EXPECT_GE(timer.stats().skipped, 3u);  // 5 ms late on a 2 ms period: deadlines skipped, not burst
}

// A loop stalled for many periods overran once but missed every deadline meanwhile: that is
// a storm too (before, a loop that ran one tick in ten was never held).
TEST(PeriodicTimerTest, AStallOfManyPeriodsCountsEveryMissedDeadline) {
  PeriodicTimer timer(1'000'000, OverrunPolicy{.hold_after = 50});  // 1 ms
  timer.Start();
  ASSERT_TRUE(timer.Wait());
  timer.BeginTick();
  timespec ts{0, 20'000'000};  // 20 periods: not yet
  nanosleep(&ts, nullptr);
  EXPECT_TRUE(timer.Wait());
  EXPECT_GE(timer.stats().overruns_in_a_row, 20u);
  timer.BeginTick();
  EXPECT_TRUE(timer.Wait());  // on time again: the count restarts
  EXPECT_EQ(timer.stats().overruns_in_a_row, 0u);
  timer.BeginTick();
  ts.tv_nsec = 60'000'000;  // 60 periods
  nanosleep(&ts, nullptr);
  EXPECT_FALSE(timer.Wait());
  EXPECT_EQ(timer.stats().overruns, 2u);
}

TEST(RealtimeTest, ReportsWhatTheOsGrantedOrRefused) {
  const RealtimeReport r = ApplyRealtime(RealtimeConfig{
      .enable = true, .priority = 1, .cpu = 0, .lock_memory = false, .cpu_dma_latency_us = -1});
  const std::string text = r.Describe();
  EXPECT_NE(text.find("SCHED_FIFO"), std::string::npos);
  if (!r.fifo) {
    EXPECT_FALSE(r.fifo_error.empty());
  } else {
    sched_param p{};
    p.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &p);  // leave the test thread as it was
  }
  EXPECT_TRUE(r.timer_slack);
}

}  // namespace
}  // namespace tactus::control
