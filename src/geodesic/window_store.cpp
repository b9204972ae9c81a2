// WindowStore: see detail/window_store.h.
#include "geodesic/detail/window_store.h"

#include <algorithm>

#include "geodesic/memory_budget.h"

namespace hcut::geodesic_detail {

WindowStore::WindowStore(int n_edges, int pool_groups) {
  head_.assign(n_edges, -1);
  finger_.assign(n_edges, -1);
  block_bits_ = n_edges >= 8192 ? 17 : 12;
  block_mask_ = (uint64_t(1) << block_bits_) - 1;
  const int n_groups = std::max(1, pool_groups > 0            ? std::min(pool_groups, n_edges)
                                   : n_edges >= kGroupedEdges ? kPoolGroups
                                                              : 1);
  edges_per_group_ = std::max(1, (n_edges + n_groups - 1) / n_groups);
  groups_.resize(n_groups);
}

void WindowStore::add_block(PoolGroup& grp) {
  const std::size_t bytes = sizeof(Win) << block_bits_;
  const std::size_t need = pool_bytes() + bytes + other_bytes_;
  if (const std::size_t all = need + (share_ ? share_->caller : 0); all > budget_)
    throw MemoryBudgetError(all, budget_);
  if (share_) share_->engine = need;
  if (!slots_) {
    // The budget bounds the pool (ids are ints: at most 2^31 slots); the address space costs
    // nothing until it is used.
    const std::size_t most = std::min(budget_, (std::size_t(1) << 31) * sizeof(Win));
    reservation_ = SlotReservation::make((most / bytes + 1) * bytes, bytes, block_bits_ >= 17);
    slots_ = reinterpret_cast<Win*>(reservation_.base());
  }
  const std::size_t b = block_used_.size();
  reservation_.commit((b + 1) * bytes);
  grp.block = int(b);
  block_used_.push_back(0);
  grp.blocks.push_back(grp.block);
}

std::size_t WindowStore::free_group(int gi, bool keep) {
  const std::size_t bytes = sizeof(Win) << block_bits_;
  const bool discard = !keep || reservation_.committed() > SlotReservation::kCachedBytes;
  std::size_t freed = 0;
  for (const int b : groups_[gi].blocks) {
    if (discard) reservation_.discard(std::size_t(b) * bytes, std::size_t(b + 1) * bytes);
    freed += std::size_t(block_used_[b]) * sizeof(Win);
  }
  return freed;
}

}  // namespace hcut::geodesic_detail
