// WindowStore: see detail/window_store.h.
#include "geodesic/detail/window_store.h"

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
  grp.block = int(blocks_.size());
  blocks_.emplace_back(static_cast<Win*>(bulk_alloc(bytes)), BlockFree{bytes});
  block_ptr_.push_back(blocks_.back().get());
  block_used_.push_back(0);
  grp.blocks.push_back(grp.block);
}

std::size_t WindowStore::free_group(int gi, bool keep) {
  std::size_t freed = 0;
  for (const int b : groups_[gi].blocks) {
    bulk_free(blocks_[b].release(), blocks_[b].get_deleter().bytes, keep);
    block_ptr_[b] = nullptr;
    freed += std::size_t(block_used_[b]) * sizeof(Win);
  }
  return freed;
}

}  // namespace hcut::geodesic_detail
