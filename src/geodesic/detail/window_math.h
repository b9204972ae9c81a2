// The maths of windows on one edge: distances, and where one window is shorter than another.
// A window with offset sigma and pseudo-source (sx, sy) in its edge's frame has the distance
// sigma + sqrt((x - sx)^2 + sy^2) at x; distances are convex along the edge.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "geodesic/detail/pool_window.h"

namespace hcut::geodesic_detail {

// Distance of window w with offset sigma at x, and its smallest value on [lo, hi] (at the foot of
// the pseudo-source clamped to the range; returning sigma + sy for a foot inside would save the
// root but costs a mispredicted branch).
inline double win_dist(const Win& w, double sigma, double x) {
  const double dx = x - w.sx;
  return sigma + std::sqrt(dx * dx + w.sy * w.sy);
}
inline double win_min_dist_on(const Win& w, double sigma, double lo, double hi) {
  return win_dist(w, sigma, std::clamp(w.sx, lo, hi));
}

inline double hyp(double x, double y) { return std::sqrt(x * x + y * y); }

// A piece of an edge during insertion: [b0, b1] owned by window `id` (-1: the new window).
struct Piece {
  double b0, b1;
  int id;
};

// A list of pieces that only grows (no allocation once it is big enough) and whose push_back is
// inlined: std::vector's was an out-of-line call in the hottest loop.
class PieceList {
 public:
  void clear() { n_ = 0; }
  bool empty() const { return n_ == 0; }
  std::size_t size() const { return n_; }
  Piece& back() { return data_[n_ - 1]; }
  const Piece& operator[](std::size_t i) const { return data_[i]; }
  void push_back(const Piece& p) {
    if (n_ == data_.size()) grow();
    data_[n_++] = p;
  }
  Piece* begin() { return data_.data(); }
  Piece* end() { return data_.data() + n_; }
  const Piece* begin() const { return data_.data(); }
  const Piece* end() const { return data_.data() + n_; }
  std::size_t capacity() const { return data_.size(); }

 private:
  [[gnu::noinline]] void grow() { data_.resize(std::max<std::size_t>(16, 2 * data_.size())); }
  std::vector<Piece> data_;
  std::size_t n_ = 0;
};

// Where window a (offset sa) is shorter than window b (offset sb) by more than kBetterTol
// (relative), on [lo, hi]: appends the maximal sub-intervals to `out` (id -1), in order.
void better_parts(const Win& a, double sa, const Win& b, double sb, double lo, double hi, PieceList& out);

// better_parts(c, sc, w, sw, lo, hi, out), bit for bit, answered from bounds when one window
// clearly dominates on [lo, hi]. c_lo and c_hi are c's distances at lo and hi.
void compare_on(const Win& c, double sc, const Win& w, double sw, double lo, double hi, double c_lo, double c_hi,
                PieceList& out);

// A radial window c (distance s + |x - sx| with sx = lo's or hi's side, along the edge from one of
// its endpoints) against any window w on [lo, hi]: c - w is monotone there (c's slope is +1 or -1,
// |w's| is at most 1), so when c is not shorter at the end nearer c's vertex it is nowhere shorter,
// and compare_on would find no piece.
inline bool radial_loses(const Win& c, double sc, const Win& w, double sw, double lo, double hi) {
  const double x = c.sx <= lo ? lo : hi;
  return win_dist(c, sc, x) >= win_dist(w, sw, x);
}

}  // namespace hcut::geodesic_detail
