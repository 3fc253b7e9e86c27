#include "tactus/core/spsc_queue.h"

#include <thread>

#include <gtest/gtest.h>

#include "snapshot_test_access.h"

namespace tactus {
namespace {

TEST(SpscQueueTest, PushesAndPopsInOrderUpToCapacity) {
  SpscQueue<int, 8> q;
  EXPECT_EQ(q.capacity(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(q.TryPush(i));
  EXPECT_FALSE(q.TryPush(99));  // full: nothing lost, nothing overwritten
  int v = -1;
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(q.TryPop(&v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.TryPop(&v));
}

TEST(SpscQueueTest, TransfersEveryItemAcrossThreadsInOrder) {
  SpscQueue<long, 64> q;
  constexpr long kCount = 200000;
  std::thread producer([&] {
    for (long i = 0; i < kCount;)
      if (q.TryPush(i)) ++i;
  });
  long expected = 0, v = 0;
  while (expected < kCount)
    if (q.TryPop(&v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  producer.join();
}

struct Sample {
  long a, b, c, d;  // written together; a torn read would show a ≠ d
};

TEST(SnapshotTest, ReadersNeverSeeATornValue) {
  Snapshot<Sample> s;
  Sample out{};
  EXPECT_FALSE(s.Read(&out));
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    for (long i = 1; !stop.load(); ++i) s.Publish({i, -i, 2 * i, i});
  });
  long last = 0, reads = 0;
  while (reads < 100000) {
    if (s.Read(&out)) {
      ASSERT_EQ(out.a, out.d);
      ASSERT_EQ(out.b, -out.a);
      ASSERT_EQ(out.c, 2 * out.a);
      ASSERT_GE(out.a, last);  // never goes back in time
      last = out.a;
      ++reads;
    }
  }
  stop = true;
  writer.join();
  EXPECT_GT(s.Version(), 0u);
}

TEST(SnapshotTest, AReadDuringAWriteIsContendedNotEmpty) {
  Snapshot<Sample> s;
  Sample out{};
  EXPECT_EQ(s.TryRead(&out), Snapshot<Sample>::ReadResult::kEmpty);
  s.Publish({1, -1, 2, 1});
  ASSERT_EQ(s.TryRead(&out), Snapshot<Sample>::ReadResult::kOk);
  EXPECT_EQ(out.a, 1);
  SnapshotTestAccess<Sample>::BeginWrite(s);  // the writer preempted mid-publish
  EXPECT_EQ(s.TryRead(&out, 50), Snapshot<Sample>::ReadResult::kContended);
  EXPECT_FALSE(s.Read(&out, 50));
  SnapshotTestAccess<Sample>::EndWrite(s);
  EXPECT_EQ(s.TryRead(&out), Snapshot<Sample>::ReadResult::kOk);
}

}  // namespace
}  // namespace tactus
