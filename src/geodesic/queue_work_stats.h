// What the propagation's queue did in one run, besides the pushes and pops themselves: the work
// that does not follow the number of windows when the queue is ill-suited to the spread of the keys.
#pragma once

namespace hcut {

struct QueueWorkStats {
  long long pushes = 0;
  long long pops = 0;
  long long buckets_scanned = 0;  // empty buckets (or occupancy words) stepped over to find the next entry
  long long entries_moved = 0;    // entries moved from the far heap into the buckets
  long long rebases = 0;          // restarts of the buckets at the smallest far key
  // The work beyond one step per push and pop.
  long long steps() const { return buckets_scanned + entries_moved + rebases; }
};

}  // namespace hcut
