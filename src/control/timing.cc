#include "tactus/control/timing.h"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <limits>

namespace tactus::control {
namespace {

std::int64_t NowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

// Buckets: [0, 1 µs) linear in 16 steps of 62.5 ns; then each octave
// [2^k µs, 2^(k+1) µs) in 16 equal steps.
int DurationHistogram::Bucket(std::int64_t ns) {
  if (ns < 0) ns = 0;
  if (ns < 1000) return static_cast<int>(ns * kSub / 1000);
  const auto us_scaled = static_cast<std::uint64_t>(ns) * kSub / 1000;        // in 1/16 µs
  const int octave = static_cast<int>(std::bit_width(us_scaled / kSub)) - 1;  // floor(log2 µs)
  if (octave >= kOctaves) return kBuckets;                                    // overflow
  const std::uint64_t base = std::uint64_t{kSub} << octave;  // 2^octave µs in 1/16 µs
  const int sub = static_cast<int>((us_scaled - base) >> octave);
  return kSub + octave * kSub + std::min(sub, kSub - 1);
}

std::int64_t DurationHistogram::UpperEdge(int bucket) {
  if (bucket < kSub) return (bucket + 1) * 1000 / kSub;
  const int octave = (bucket - kSub) / kSub;
  const int sub = (bucket - kSub) % kSub;
  return (std::int64_t{1000} << octave) * (kSub + sub + 1) / kSub;
}

// In the 1/16 µs units of Bucket: sub-µs bin b starts at b; octave o, step s
// at (16 + s)·2^o; the end of the last bin is 32·2^(kOctaves − 1).
double DurationHistogram::BinLowerEdgeNs(int b) {
  if (b < kSub) return b * 1000.0 / kSub;
  const int octave = (b - kSub) / kSub;
  const int sub = (b - kSub) % kSub;
  return static_cast<double>(std::int64_t{kSub + sub} << octave) * 1000.0 / kSub;
}

void DurationHistogram::Record(std::int64_t ns) {
  ++counts_[static_cast<std::size_t>(Bucket(ns))];
  ++count_;
  max_ns_ = std::max(max_ns_, ns);
}

void DurationHistogram::Clear() { *this = DurationHistogram{}; }

void DurationHistogram::Merge(const DurationHistogram& other) {
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
  count_ += other.count_;
  max_ns_ = std::max(max_ns_, other.max_ns_);
}

std::int64_t DurationHistogram::Quantile(double q) const {
  if (count_ == 0) return 0;
  const auto rank =
      static_cast<std::uint64_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1)) + 1;
  std::uint64_t seen = 0;
  for (int b = 0; b <= kBuckets; ++b) {
    seen += counts_[static_cast<std::size_t>(b)];
    if (seen >= rank) return b == kBuckets ? max_ns_ : std::min(UpperEdge(b), max_ns_);
  }
  return max_ns_;
}

LoopSummary Summarize(const LoopStats& s) {
  LoopSummary out;
  out.ticks = s.ticks;
  out.overruns = s.overruns;
  out.skipped = s.skipped;
  out.wake_p50_ns = s.wake_latency.Quantile(0.5);
  out.wake_p99_ns = s.wake_latency.Quantile(0.99);
  out.wake_p999_ns = s.wake_latency.Quantile(0.999);
  out.wake_max_ns = s.wake_latency.max_ns();
  out.compute_p50_ns = s.compute.Quantile(0.5);
  out.compute_p99_ns = s.compute.Quantile(0.99);
  out.compute_max_ns = s.compute.max_ns();
  out.period_max_ns = s.period.max_ns();
  return out;
}

std::string RealtimeReport::Describe() const {
  std::string out;
  out += fifo ? "SCHED_FIFO on" : "SCHED_FIFO refused (" + fifo_error + ")";
  out += memory_locked ? ", memory locked" : ", mlockall refused (" + memory_error + ")";
  out += pinned ? ", pinned"
                : (pin_error.empty() ? ", not pinned" : ", pinning refused (" + pin_error + ")");
  out += timer_slack ? ", timer slack 1 ns" : ", default timer slack";
  out += dma_latency ? ", cpu_dma_latency held" : "";
  return out;
}

RealtimeReport ApplyRealtime(const RealtimeConfig& config) {
  RealtimeReport r;
  if (!config.enable) {
    r.fifo_error = r.memory_error = "disabled in config";
    return r;
  }
  // Keep the CPUs out of deep idle states, as cyclictest does: waking from
  // them is most of the wake-up latency on these VMs (it halved the median).
  if (config.cpu_dma_latency_us >= 0) {
    const int fd = open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
    if (fd >= 0) {
      const std::int32_t value = config.cpu_dma_latency_us;
      if (write(fd, &value, sizeof value) == static_cast<ssize_t>(sizeof value)) {
        r.dma_latency = true;
        r.dma_latency_fd = std::shared_ptr<int>(new int(fd), [](int* p) {
          close(*p);
          delete p;
        });
      } else {
        close(fd);
      }
    }
  }
  // 1 ns timer slack: measured here to cut the idle wake-up median ~3× (docs/architecture.md).
  r.timer_slack = prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) == 0;
  if (config.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      r.memory_locked = true;
    } else {
      r.memory_error = std::strerror(errno);
    }
  } else {
    r.memory_error = "disabled in config";
  }
  if (config.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<unsigned>(config.cpu), &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (rc == 0) {
      r.pinned = true;
    } else {
      r.pin_error = std::strerror(rc);
    }
  }
  sched_param param{};
  param.sched_priority = config.priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (rc == 0) {
    r.fifo = true;
  } else {
    r.fifo_error = std::strerror(rc);
  }
  return r;
}

PeriodicTimer::PeriodicTimer(std::int64_t period_ns, OverrunPolicy policy)
    : period_ns_(period_ns), policy_(policy) {}

void PeriodicTimer::Start() {
  last_wake_ns_ = NowNs();
  deadline_ns_ = last_wake_ns_ + period_ns_;
  tick_start_ns_ = last_wake_ns_;
}

void PeriodicTimer::BeginTick() { tick_start_ns_ = NowNs(); }

bool PeriodicTimer::Wait() {
  const std::int64_t end = NowNs();
  stats_.compute.Record(end - tick_start_ns_);
  ++stats_.ticks;
  bool keep_going = true;
  if (end > deadline_ns_) {
    // More than a whole period late: the deadlines passed meanwhile are skipped, not run in a
    // burst, and each counts as missed (a loop stalled for 60 periods missed 60 in a row,
    // though it overran only once).
    const std::int64_t behind = (end - deadline_ns_) / period_ns_;
    ++stats_.overruns;
    stats_.overruns_in_a_row = static_cast<std::uint32_t>(
        std::min<std::int64_t>(stats_.overruns_in_a_row + 1 + behind,
                               std::numeric_limits<std::uint32_t>::max()));
    if (stats_.overruns_in_a_row >= policy_.hold_after) keep_going = false;
    if (behind > 0) {
      stats_.skipped += static_cast<std::uint64_t>(behind);
      deadline_ns_ += behind * period_ns_;
    }
  } else {
    stats_.overruns_in_a_row = 0;
  }
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns_ / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns_ % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
  const std::int64_t wake = NowNs();
  stats_.wake_latency.Record(wake - deadline_ns_);
  stats_.period.Record(wake - last_wake_ns_);
  last_wake_ns_ = wake;
  deadline_ns_ += period_ns_;
  return keep_going;
}

}  // namespace tactus::control
