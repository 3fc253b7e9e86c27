#pragma once
/// @file
/// Honest loop timing: allocation-free histograms of wake-up latency, period and compute time
/// (quantiles, maximum, overruns), and the real-time thread set-up (SCHED_FIFO, mlockall, pinning,
/// 1 ns timer slack) reporting what the OS refused (docs/architecture.md §4).

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "tactus/core/clock.h"

namespace tactus::control {

/// Log-linear histogram of durations from 0 to ~1 s: 16 sub-buckets per
/// power of two above 1 µs (≤ 6 % relative resolution), exact max.
/// Record is O(1), allocation-free and real-time safe; not thread-safe.
class DurationHistogram {
 public:
  void Record(std::int64_t ns);
  void Clear();
  std::uint64_t count() const { return count_; }
  std::int64_t max_ns() const { return max_ns_; }
  /// The q-quantile (q in [0, 1]) [ns], the upper edge of its bucket.
  std::int64_t Quantile(double q) const;
  /// Adds another histogram's samples (e.g. per-window → whole run).
  void Merge(const DurationHistogram& other);

 private:
  static constexpr int kSub = 16;
  static constexpr int kOctaves = 21;  // 1 µs · 2^20 ≈ 1 s
  static constexpr int kBuckets = kSub + kSub * kOctaves;

 public:
  /// The fixed bins, for reports: bin b in [0, kNumBins) holds the samples
  /// in [BinLowerEdgeNs(b), BinLowerEdgeNs(b + 1)) [ns] (exact: multiples of
  /// 62.5 ns); b = kNumBins is the overflow (≥ BinLowerEdgeNs(kNumBins)).
  /// bin_count(b), b in [0, kNumBins], is O(1) and allocation-free.
  static constexpr int kNumBins = kBuckets;
  std::uint64_t bin_count(int b) const { return counts_[static_cast<std::size_t>(b)]; }
  static double BinLowerEdgeNs(int b);

 private:
  static int Bucket(std::int64_t ns);
  static std::int64_t UpperEdge(int bucket);
  std::array<std::uint64_t, kBuckets + 1> counts_{};  // last: overflow
  std::uint64_t count_ = 0;
  std::int64_t max_ns_ = 0;
};

/// What the control loop reports about its own timing.
struct LoopStats {
  DurationHistogram wake_latency;  ///< actual wake − deadline
  DurationHistogram period;        ///< wake − previous wake
  DurationHistogram compute;       ///< tick start → tick end
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;  ///< ticks that ended after the next deadline
  std::uint64_t skipped = 0;   ///< periods skipped to catch up
  std::uint32_t overruns_in_a_row = 0;  ///< deadlines missed in a row, skipped ones included
};

/// Plain-old-data summary of LoopStats, for status messages and JSON.
struct LoopSummary {
  std::uint64_t ticks = 0, overruns = 0, skipped = 0;
  std::int64_t wake_p50_ns = 0, wake_p99_ns = 0, wake_p999_ns = 0, wake_max_ns = 0;
  std::int64_t compute_p50_ns = 0, compute_p99_ns = 0, compute_max_ns = 0;
  std::int64_t period_max_ns = 0;
};
LoopSummary Summarize(const LoopStats& stats);

/// Real-time thread settings (config/tactusd.yaml, `realtime`).
struct RealtimeConfig {
  bool enable = true;  ///< try SCHED_FIFO, mlockall, pinning, timer slack
  int priority = 80;   ///< SCHED_FIFO priority (1..99)
  int cpu = -1;        ///< CPU to pin the control thread to; −1: none
  bool lock_memory = true;
  /// Hold /dev/cpu_dma_latency at this many µs (0: no deep C-states) while
  /// the report lives, as cyclictest does; < 0 leaves it alone.
  int cpu_dma_latency_us = 0;
};

/// What `ApplyRealtime` obtained; `Describe` says it in one line for the log.
struct RealtimeReport {
  bool fifo = false, memory_locked = false, pinned = false, timer_slack = false;
  bool dma_latency = false;  ///< /dev/cpu_dma_latency held (released with the last copy)
  std::string fifo_error, memory_error, pin_error;
  std::shared_ptr<int> dma_latency_fd;  ///< the open request; closing it releases it
  std::string Describe() const;
};

/// Applies the settings to the calling thread (call it first thing on the
/// control thread, before the loop). Never throws; refusals are reported.
RealtimeReport ApplyRealtime(const RealtimeConfig& config);

/// Overrun policy: count every overrun; when a tick ends more than a whole
/// period late, skip the missed deadlines instead of running a burst; after
/// `hold_after` deadlines missed in a row (a tick that ends k whole periods
/// late missed k + 1: a stalled loop is a storm too) the loop asks the
/// supervisor to hold.
struct OverrunPolicy {
  std::uint32_t hold_after = 50;
};

/// Sleeps to absolute deadlines on CLOCK_MONOTONIC and keeps LoopStats.
/// Used by the real-time control thread: Wait() returns at each deadline.
class PeriodicTimer {
 public:
  PeriodicTimer(std::int64_t period_ns, OverrunPolicy policy);
  /// Sets the first deadline one period from now.
  void Start();
  /// Marks the end of a tick's work, then sleeps until the next deadline.
  /// Returns false when the overrun policy asks for a hold. Real-time safe.
  bool Wait();
  /// Marks the start of a tick's work (call right after Wait returns).
  void BeginTick();
  const LoopStats& stats() const { return stats_; }
  void ClearStats() { stats_ = LoopStats{}; }

 private:
  std::int64_t period_ns_;
  OverrunPolicy policy_;
  std::int64_t deadline_ns_ = 0;
  std::int64_t last_wake_ns_ = 0;
  std::int64_t tick_start_ns_ = 0;
  LoopStats stats_;
};

}  // namespace tactus::control
