// The priority queue of the cut module's Dijkstra searches (source_tree.cpp, shorten_cut.cpp): a
// binary min-heap of vertices keyed by distance that holds each vertex at most once, lowering the
// key of a waiting vertex in place instead of queueing it again. It pops in increasing (key,
// vertex), so on equal keys the smaller vertex first: the order in which a heap of (key, vertex)
// pairs with lazy deletion pops its current entries, so a search gives the same result with
// either, with fewer entries moved (one per vertex instead of one per improvement).
#pragma once

#include <cstddef>
#include <vector>

namespace hcut::detail {

class VertexHeap {
 public:
  // Vertices 0 .. n - 1.
  explicit VertexHeap(int n = 0) : position_(static_cast<std::size_t>(n), -1) {}

  bool empty() const { return items_.empty(); }

  // Queues v with `key`, or lowers v's key to `key` if v is waiting with a larger one.
  void push_or_lower(int v, double key) {
    int i = position_[v];
    if (i < 0) {
      i = static_cast<int>(items_.size());
      items_.push_back({key, v});
    } else if (!(key < items_[i].key)) {
      return;
    }
    sift_up(i, {key, v});
  }

  // Removes the waiting vertex of least (key, vertex); `key` and `vertex` receive it.
  // Precondition: !empty().
  void pop(double& key, int& vertex) {
    key = items_[0].key, vertex = items_[0].vertex;
    position_[vertex] = -1;
    const Item last = items_.back();
    items_.pop_back();
    if (!items_.empty()) sift_down(0, last);
  }

  // Empties the queue (the vertices still waiting are forgotten).
  void clear() {
    for (const Item& it : items_) position_[it.vertex] = -1;
    items_.clear();
  }

  void reserve(std::size_t n) { items_.reserve(n); }

 private:
  struct Item {
    double key;
    int vertex;
  };
  static bool before(const Item& x, const Item& y) { return x.key < y.key || (x.key == y.key && x.vertex < y.vertex); }
  // Puts `item` at hole i or above it.
  void sift_up(int i, Item item) {
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!before(item, items_[parent])) break;
      place(i, items_[parent]);
      i = parent;
    }
    place(i, item);
  }
  // Puts `item` at hole i or below it.
  void sift_down(int i, Item item) {
    const int n = static_cast<int>(items_.size());
    for (;;) {
      int child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && before(items_[child + 1], items_[child])) ++child;
      if (!before(items_[child], item)) break;
      place(i, items_[child]);
      i = child;
    }
    place(i, item);
  }
  void place(int i, const Item& item) {
    items_[i] = item;
    position_[item.vertex] = i;
  }

  std::vector<Item> items_;
  std::vector<int> position_;  // per vertex: its index in items_, -1 when it is not waiting
};

}  // namespace hcut::detail
