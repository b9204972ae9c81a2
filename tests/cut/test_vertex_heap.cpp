// detail::VertexHeap, the queue of the cut module's Dijkstra searches: it must pop in increasing
// (key, vertex) order, with each vertex's lowest key, as a heap of pairs with lazy deletion does
// (the trees and the shortener's paths rely on that order to stay the same).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "cut/detail/vertex_heap.h"

namespace {

using hcut::detail::VertexHeap;

std::vector<std::pair<double, int>> drain(VertexHeap& heap) {
  std::vector<std::pair<double, int>> out;
  while (!heap.empty()) {
    double key;
    int v;
    heap.pop(key, v);
    out.push_back({key, v});
  }
  return out;
}

TEST(VertexHeap, PopsByKeyThenVertexWithEachVertexsLowestKey) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 200);
    VertexHeap heap(n);
    std::vector<double> lowest(n, -1);
    // Keys from a few values, so that ties are common; a vertex's key only goes down.
    std::uniform_int_distribution<int> key(0, 9), vertex(0, n - 1);
    for (int i = 0; i < 4 * n; ++i) {
      const int v = vertex(rng);
      const double k = key(rng);
      if (lowest[v] >= 0 && !(k < lowest[v])) continue;
      lowest[v] = k;
      heap.push_or_lower(v, k);
    }
    std::vector<std::pair<double, int>> expected;
    for (int v = 0; v < n; ++v)
      if (lowest[v] >= 0) expected.push_back({lowest[v], v});
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(drain(heap), expected) << "trial " << trial;
  }
}

TEST(VertexHeap, AHigherKeyLeavesAWaitingVertexAsItIs) {
  VertexHeap heap(3);
  heap.push_or_lower(2, 1.0);
  heap.push_or_lower(2, 5.0);
  heap.push_or_lower(0, 1.0);
  const std::vector<std::pair<double, int>> expected{{1.0, 0}, {1.0, 2}};
  EXPECT_EQ(drain(heap), expected);
}

TEST(VertexHeap, ClearForgetsTheWaitingVerticesAndAPoppedVertexCanComeBack) {
  VertexHeap heap(4);
  heap.push_or_lower(1, 2.0);
  heap.push_or_lower(3, 1.0);
  double key;
  int v;
  heap.pop(key, v);
  EXPECT_EQ(v, 3);
  heap.clear();
  EXPECT_TRUE(heap.empty());
  // Both are new again: 1 with a higher key than it had, 3 after it was popped.
  heap.push_or_lower(1, 4.0);
  heap.push_or_lower(3, 0.5);
  const std::vector<std::pair<double, int>> expected{{0.5, 3}, {4.0, 1}};
  EXPECT_EQ(drain(heap), expected);
}

}  // namespace
