#pragma once
// Test-only: holds a Snapshot's write open (its sequence odd), as a writer
// preempted between the two halves of Publish leaves it.

#include "tactus/core/spsc_queue.h"

namespace tactus {

template <typename T>
struct SnapshotTestAccess {
  static void BeginWrite(Snapshot<T>& s) {
    s.seq_.store(s.seq_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }
  static void EndWrite(Snapshot<T>& s) {
    s.seq_.store(s.seq_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }
};

}  // namespace tactus
