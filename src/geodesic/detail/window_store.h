// Window storage of the propagation: a pool of fixed blocks (free lists, no per-window allocation,
// indices stay valid as it grows) and, per edge, a singly linked list of its windows sorted by b0
// (they never overlap) with a finger where the last insertion on the edge began. The blocks lie
// one after the other in one reservation of address space (slot_reservation.h), so a window's id
// is its index there.
//
// Pool groups: the windows of edges [g * edges_per_group, (g + 1) * edges_per_group) live in group
// g's blocks only (edge lists and free lists stay inside a group), so the field can be assembled
// while the pool is freed group by group, and the pool and the field never exist whole at the same
// time. One group on small meshes: the slots are then handed out exactly in the order of a single
// pool.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geodesic/bulk_memory.h"
#include "geodesic/detail/pool_window.h"
#include "geodesic/detail/slot_reservation.h"
#include "geodesic/memory_budget.h"

namespace hcut::geodesic_detail {

class WindowStore {
 public:
  // n_edges edges; pool_groups as ExactGeodesicOptions::pool_groups (0: automatic).
  WindowStore(int n_edges, int pool_groups);

  // (Ids are never negative here.)
  Win& win(int i) { return slots_[uint32_t(i)]; }
  const Win& win(int i) const { return slots_[uint32_t(i)]; }

  // First window of edge e's list, or -1; the edge's finger (a window to start walks from), or -1.
  int& head(int e) { return head_[e]; }
  int head(int e) const { return head_[e]; }
  int& finger(int e) { return finger_[e]; }

  // A slot for a window on edge e, from e's group (its version is the slot's; every other field is
  // the caller's to write).
  int alloc(int e) {
    PoolGroup& grp = groups_[group_of(e)];
    int id;
    if (grp.free >= 0) {
      id = grp.free;
      grp.free = win(id).next;
      // The next slot handed out is read then (its link and stamp): freed long ago, it is rarely
      // in cache.
      if (grp.free >= 0) __builtin_prefetch(&win(grp.free));
    } else {
      if (grp.block < 0 || uint64_t(block_used_[grp.block]) > block_mask_) add_block(grp);
      id = (grp.block << int(block_bits_)) | block_used_[grp.block]++;
      ++pool_slots_;
      win(id).version = 0;
    }
    ++alive_;
    peak_alive_ = std::max(peak_alive_, alive_);
    ++created_;
    return id;
  }
  // Frees slot id (its window's edge picks the group): state kFree, version bumped.
  void release(int id) {
    Win& w = win(id);
    free_slot(groups_[group_of(w.edge)], id);
  }
  // Frees the slots ids[0..n) of edge e's windows, in that order (as n calls of release()).
  void release_edge(int e, const uint32_t* ids, std::size_t n) {
    PoolGroup& grp = groups_[group_of(e)];
    for (std::size_t k = 0; k < n; ++k) free_slot(grp, int(ids[k]));
  }

  int n_groups() const { return int(groups_.size()); }
  int edges_per_group() const { return edges_per_group_; }
  // Calls fn(id, window) for every live window of group gi, in slot order.
  template <class Fn>
  void for_each_in_group(int gi, Fn&& fn) const {
    for (const int b : groups_[gi].blocks)
      for (int k = 0; k < block_used_[b]; ++k) {
        const int id = (b << int(block_bits_)) | k;
        if (win(id).state != kFree) fn(id, win(id));
      }
  }
  // Frees group gi's blocks (their pages back to the system at once unless keep, and the pool
  // still small enough to be cached for the next computation); returns the bytes of the slots they
  // had handed out.
  std::size_t free_group(int gi, bool keep);

  std::size_t alive() const { return alive_; }
  std::size_t peak_alive() const { return peak_alive_; }
  long long created() const { return created_; }
  // Bytes of the slots ever handed out (a block's untouched tail is never faulted in).
  std::size_t pool_bytes() const { return pool_slots_ * sizeof(Win); }
  // Bytes of the per-edge lists and fingers.
  std::size_t edge_bytes() const { return (head_.capacity() + finger_.capacity()) * 4; }
  // The memory budget: a new block is refused (MemoryBudgetError) when the slots handed out, the
  // block and other_bytes (the caller's arrays) would pass budget_bytes, with share->caller when
  // a share is given (which then learns each admitted total as share->engine).
  void set_budget(std::size_t budget_bytes, std::size_t other_bytes, MemoryBudgetShare* share = nullptr) {
    budget_ = budget_bytes;
    other_bytes_ = other_bytes;
    share_ = share;
    if (share_) share_->engine = other_bytes;
  }

 private:
  struct PoolGroup {
    int free = -1;            // free list of slots
    int block = -1;           // the block being filled
    std::vector<int> blocks;  // its blocks, indices into blocks_
  };
  static constexpr int kPoolGroups = 8;
  static constexpr int kGroupedEdges = 65536;

  // (No division with one group, the summaries' case: it runs for every slot handed out or freed.)
  int group_of(int e) const { return groups_.size() == 1 ? 0 : e / edges_per_group_; }
  [[gnu::noinline]] void add_block(PoolGroup& grp);
  void free_slot(PoolGroup& grp, int id) {
    Win& w = win(id);
    w.state = kFree;
    ++w.version;
    w.next = grp.free;
    grp.free = id;
    --alive_;
  }

  // Blocks are 2^17 windows, exactly three huge pages (6 MB: 2^15 windows, 1.5 MB, would end in a
  // part of a huge page, which the kernel backs whole), on meshes big enough to fill one; 192 KB
  // on small ones, where huge pages would mostly be zeroed for nothing (their reservation is not
  // advised as huge pages). Uninitialised: every slot is written when allocated.
  uint64_t block_bits_ = 17;
  uint64_t block_mask_ = (uint64_t(1) << 17) - 1;
  SlotReservation reservation_;  // made at the first block, once the budget is known
  Win* slots_ = nullptr;         // its start: slot id is slots_[id]
  std::vector<int> block_used_;  // slots handed out, per block (block b holds ids b << block_bits_ on)
  std::size_t pool_slots_ = 0;   // slots handed out, all blocks
  std::vector<PoolGroup> groups_;
  int edges_per_group_ = 1;
  BulkVector<int> head_;
  BulkVector<int> finger_;
  std::size_t alive_ = 0, peak_alive_ = 0;
  long long created_ = 0;
  std::size_t budget_ = std::size_t(-1), other_bytes_ = 0;
  MemoryBudgetShare* share_ = nullptr;
};

}  // namespace hcut::geodesic_detail
