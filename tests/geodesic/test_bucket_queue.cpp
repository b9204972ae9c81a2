// BucketQueue (src/geodesic/detail/bucket_queue.h): every entry comes out exactly once, in key order up to
// one bucket width, including keys far beyond the buckets (the heap and the rebase) and keys that
// fall below the current bucket by round-off; and the work to find the next entry stays bounded
// however sparse the keys are.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geodesic/detail/bucket_queue.h"

namespace hcut {
namespace {

TEST(BucketQueue, PopsEveryEntryOnceInOrderUpToTheWidth) {
  const double width = 0.5;
  BucketQueue q(width, 16);  // 16 buckets cover keys [0, 8): most keys below go through the heap
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> key(0, 1000);
  std::vector<int> seen(20000, 0);
  uint32_t next_id = 0;
  for (; next_id < 5000; ++next_id) q.push(QueueEntry{key(rng), next_id, 0});
  double last = -1, low = 0;
  std::size_t popped = 0;
  while (!q.empty()) {
    const QueueEntry* peeked = q.peek();
    const uint32_t peek_id = peeked ? peeked->id : 0xffffffffu;
    const QueueEntry e = q.pop();
    if (peeked) {
      EXPECT_EQ(e.id, peek_id);
    }
    ++popped;
    ++seen[e.id];
    // Monotone up to one bucket: nothing smaller than the previous key's bucket start.
    EXPECT_GE(e.key, low - 1e-9) << "entry " << e.id;
    EXPECT_GE(e.key, last - width - 1e-9);
    last = e.key;
    low = q.lower_bound();
    EXPECT_LE(low, e.key + 1e-9);
    // Like the propagation: new keys at or above the one just popped, some far ahead.
    if (next_id < 20000 && popped % 2 == 0) {
      const double k = e.key + (popped % 10 == 0 ? 300.0 : 0.3 * (popped % 7));
      q.push(QueueEntry{k, next_id++, 0});
    }
  }
  EXPECT_EQ(popped, std::size_t(next_id));
  for (uint32_t i = 0; i < next_id; ++i) EXPECT_EQ(seen[i], 1) << "entry " << i;
}

// The exact order, not just its key order: the engine's field depends on which of two windows of
// equal distance is propagated first. Per bucket last in, first out, with buckets holding many
// more entries than one chunk of the queue's storage and pushes between the pops, against a
// model of plain per-bucket stacks.
TEST(BucketQueue, PopOrderIsLastInFirstOutPerBucket) {
  const double width = 1.0;
  const std::size_t n_buckets = 64;
  BucketQueue q(width, n_buckets);
  std::vector<std::vector<uint32_t>> model(n_buckets);
  std::size_t cur = 0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ahead(0, 3);
  std::vector<double> key_of;
  const auto push = [&](double k) {
    const uint32_t id = uint32_t(key_of.size());
    key_of.push_back(k);
    q.push(QueueEntry{k, id, 0});
    const std::size_t b = std::max(cur, std::size_t(k / width));
    model[b].push_back(id);
  };
  for (int i = 0; i < 400; ++i) push(ahead(rng));  // a hundred-odd entries in each of the first buckets
  std::size_t popped = 0;
  while (!q.empty()) {
    while (model[cur].empty()) ++cur;
    const uint32_t expect = model[cur].back();
    model[cur].pop_back();
    const QueueEntry e = q.pop();
    ASSERT_EQ(e.id, expect) << "pop " << popped;
    EXPECT_EQ(e.key, key_of[e.id]);
    ++popped;
    // Children a little farther on (some into the bucket being drained), until the keys near the end.
    if (key_of.size() < 6000 && e.key + 3 < double(n_buckets) * width)
      for (int k = int(popped % 3); k > 0; --k) push(std::max(e.key + ahead(rng) - 0.5, 0.0));
  }
  EXPECT_EQ(popped, key_of.size());
  EXPECT_GT(key_of.size(), std::size_t(3000));
}

TEST(BucketQueue, KeyBelowTheCurrentBucketGoesIntoIt) {
  BucketQueue q(1.0, 8);
  q.push(QueueEntry{5.2, 1, 0});
  q.push(QueueEntry{5.9, 2, 0});
  EXPECT_EQ(q.pop().id, 2u);              // same bucket: last in, first out
  q.push(QueueEntry{5.0 - 1e-15, 3, 0});  // round-off below the bucket being drained
  EXPECT_EQ(q.pop().id, 3u);
  EXPECT_EQ(q.pop().id, 1u);
  EXPECT_TRUE(q.empty());
}

TEST(BucketQueue, NonFiniteKeysStillComeOut) {
  BucketQueue q(1.0, 4);
  q.push(QueueEntry{std::numeric_limits<double>::infinity(), 1, 0});
  q.push(QueueEntry{2.0, 2, 0});
  q.push(QueueEntry{1e300, 3, 0});
  EXPECT_EQ(q.pop().id, 2u);
  EXPECT_EQ(q.pop().id, 3u);
  EXPECT_EQ(q.pop().id, 1u);
  EXPECT_TRUE(q.empty());
}

// Keys a few hundred buckets apart, pushed as the propagation does (each new key at or above the one
// just popped): a scan bucket by bucket would step over every empty bucket between them.
TEST(BucketQueue, SparseKeysCostBoundedStepsPerPop) {
  const std::size_t buckets = std::size_t(1) << 16;
  BucketQueue q(1.0, buckets);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> gap(100, 900);
  double key = 0;
  for (uint32_t i = 0; i < 64; ++i) q.push(QueueEntry{key += gap(rng), i, 0});
  uint32_t next_id = 64;
  double last = 0;
  while (!q.empty()) {
    const QueueEntry e = q.pop();
    EXPECT_GE(e.key, last);  // a bucket per key here: exact order
    last = e.key;
    if (next_id < 20000) q.push(QueueEntry{key += gap(rng), next_id++, 0});
  }
  const QueueWorkStats& w = q.work();
  EXPECT_EQ(w.pops, 20000);
  EXPECT_EQ(w.pushes, 20000);
  // A word of the occupancy bitmap per pop, plus the word-level words up to the next non-empty one
  // (at most buckets / 4096 of them), plus each far entry moved once and a rebase per 65,536 widths.
  EXPECT_LE(double(w.steps()) / double(w.pops), 4.0)
      << w.buckets_scanned << " scanned, " << w.entries_moved << " moved, " << w.rebases << " rebases";
}

}  // namespace
}  // namespace hcut
