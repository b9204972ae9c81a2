#include "param/boundary_map.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mesh/errors.h"
#include "param/stretch.h"

namespace hcut {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError("boundary map: " + what); }

// Re-orients the loop to the faces' direction and rotates it to the start vertex.
std::vector<int> oriented_loop(const Mesh& disk, const std::vector<int>& boundary_loop,
                               const std::vector<int>& input_vertex) {
  const int n = static_cast<int>(boundary_loop.size());
  const int nv = static_cast<int>(disk.n_vertices());
  std::vector<char> seen(nv, 0);
  for (int v : boundary_loop) {
    if (v < 0 || v >= nv) fail("loop vertex " + std::to_string(v) + " is not a disk vertex");
    if (!disk.is_boundary(disk.vertex_handle(v)))
      fail("loop vertex " + std::to_string(v) + " is not on the disk's boundary");
    if (seen[v]) fail("vertex " + std::to_string(v) + " occurs twice in the boundary loop");
    seen[v] = 1;
  }
  int boundary_vertices = 0;
  for (auto v : disk.vertices())
    if (disk.is_boundary(v) && !disk.is_isolated(v)) ++boundary_vertices;
  if (boundary_vertices != n)
    fail("the disk has " + std::to_string(boundary_vertices) + " boundary vertices but the loop has " +
         std::to_string(n) + " (more than one boundary loop?)");
  // Direction: does loop[i] -> loop[i+1] run along a face halfedge (true) or a boundary one?
  int along_faces = -1;
  for (int i = 0; i < n; ++i) {
    const auto a = disk.vertex_handle(boundary_loop[i]);
    const auto b = disk.vertex_handle(boundary_loop[(i + 1) % n]);
    const auto h = disk.find_halfedge(a, b);
    if (!h.is_valid() || !disk.is_boundary(disk.edge_handle(h)))
      fail("loop vertices " + std::to_string(a.idx()) + " and " + std::to_string(b.idx()) +
           " are not joined by a boundary edge");
    const int dir = disk.is_boundary(h) ? 0 : 1;
    if (along_faces == -1) along_faces = dir;
    if (dir != along_faces) fail("the boundary loop changes direction at vertex " + std::to_string(a.idx()));
  }
  std::vector<int> loop = boundary_loop;
  if (along_faces == 0) std::reverse(loop.begin(), loop.end());
  int start = 0;
  for (int i = 1; i < n; ++i) {
    const int a = loop[i], b = loop[start];
    if (input_vertex[a] < input_vertex[b] || (input_vertex[a] == input_vertex[b] && a < b)) start = i;
  }
  std::rotate(loop.begin(), loop.begin() + start, loop.end());
  return loop;
}

constexpr double kMaxEdgeToMedian = 1e3;

// cum[i] = arc length from loop[0] to loop[i]; cum[n] = the loop's length.
std::vector<double> arc_lengths(const Mesh& disk, const std::vector<int>& loop) {
  const int n = static_cast<int>(loop.size());
  std::vector<double> len(n);
  double total = 0;
  for (int i = 0; i < n; ++i) {
    len[i] = (disk.point(disk.vertex_handle(loop[(i + 1) % n])) - disk.point(disk.vertex_handle(loop[i]))).norm();
    total += len[i];
  }
  // Cap huge edges at kMaxEdgeToMedian times the median: one edge out to a far vertex would
  // otherwise crowd every other boundary vertex into a stretch of the boundary too short for double
  // precision (fuzz_pipeline: a 2e10-long spike on a unit torus left spacings of 1e-7, and a face
  // with three boundary vertices came out with negative area).
  if (n > 0) {
    std::vector<double> sorted = len;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double cap = kMaxEdgeToMedian * sorted[n / 2];
    if (cap > 0) {
      total = 0;
      for (double& l : len) total += (l = std::min(l, cap));
    }
  }
  // Floor tiny edges so that positions are strictly increasing; all-zero loops become uniform.
  const double floor = total > 0 ? 1e-6 * total / n : 1.0;
  std::vector<double> cum(n + 1, 0.0);
  for (int i = 0; i < n; ++i) cum[i + 1] = cum[i] + std::max(len[i], floor);
  return cum;
}

std::vector<int> square_corners(const std::vector<double>& cum) {
  const int n = static_cast<int>(cum.size()) - 1;
  std::vector<int> c(5, 0);
  c[4] = n;
  int i = 0;
  for (int k = 1; k <= 3; ++k) {
    const double target = cum[n] * k / 4;
    // cum is increasing: walk forward to the nearest index (ties: the earlier).
    while (i + 1 < n && std::abs(cum[i + 1] - target) < std::abs(cum[i] - target)) ++i;
    c[k] = std::clamp(i, c[k - 1] + 1, n - 4 + k);
    i = std::max(i, c[k]);
  }
  return c;
}

const Vec2 kSquareCorner[5] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)};

// 3D area of the faces behind the chord halfedge region that starts at boundary edge
// (loop[i], loop[i+1]), without crossing `chord` or a boundary edge.
double region_area(const Mesh& disk, int a, int b, Mesh::EdgeHandle chord) {
  auto h = disk.find_halfedge(disk.vertex_handle(a), disk.vertex_handle(b));
  if (disk.is_boundary(h)) h = disk.opposite_halfedge_handle(h);
  std::vector<Mesh::FaceHandle> stack{disk.face_handle(h)};
  std::vector<char> done(disk.n_faces(), 0);
  done[stack[0].idx()] = 1;
  double area = 0;
  while (!stack.empty()) {
    const auto f = stack.back();
    stack.pop_back();
    const auto h0 = disk.halfedge_handle(f);
    const auto h1 = disk.next_halfedge_handle(h0);
    const auto p0 = disk.point(disk.from_vertex_handle(h0));
    area +=
        OpenMesh::cross(disk.point(disk.to_vertex_handle(h0)) - p0, disk.point(disk.to_vertex_handle(h1)) - p0).norm() /
        2;
    for (auto hh : disk.fh_range(f)) {
      const auto e = disk.edge_handle(hh);
      if (e == chord || disk.is_boundary(e)) continue;
      const auto g = disk.face_handle(disk.opposite_halfedge_handle(hh));
      if (g.is_valid() && !done[g.idx()]) {
        done[g.idx()] = 1;
        stack.push_back(g);
      }
    }
  }
  return area;
}

// Lifts the arcs behind the outermost same-side dividing edges onto circular arcs (see header).
void bulge(const Mesh& disk, const std::vector<int>& loop, const std::vector<int>& c, std::vector<Vec2>& position,
           BoundaryMap& out, const BoundaryMapOptions& options) {
  const bool apply = options.bulge_dividing_edges;
  const int n = static_cast<int>(loop.size());
  std::vector<int> pos(disk.n_vertices(), -1);
  for (int i = 0; i < n; ++i) pos[loop[i]] = i;
  struct Chord {
    int side, lo, hi;
    Mesh::EdgeHandle edge;
  };
  std::vector<Chord> chords;
  for (auto e : disk.edges()) {
    if (disk.is_boundary(e)) continue;
    const auto h = disk.halfedge_handle(e, 0);
    int i = pos[disk.from_vertex_handle(h).idx()], j = pos[disk.to_vertex_handle(h).idx()];
    if (i < 0 || j < 0) continue;
    if (i > j) std::swap(i, j);
    for (int k = 0; k < 4; ++k) {
      if (c[k] <= i && j <= c[k + 1])
        chords.push_back({k, i, j, e});
      else if (k == 3 && i == 0 && j >= c[3])
        chords.push_back({3, j, n, e});
    }
  }
  out.straight_dividing_edges = static_cast<int>(chords.size());
  if (!apply || chords.empty()) return;
  out.straight_dividing_edges = 0;
  // Curved sides first (see header): straight sides are only weakly convex, and a long thin
  // finger of the disk whose two flanks land on one side is squeezed onto it exponentially
  // along its length, below double precision (zero-area faces).
  if (options.side_sagitta > 0) {
    const double sag = options.side_sagitta;
    const double radius = (0.25 + sag * sag) / (2 * sag);
    for (int k = 0; k < 4; ++k) {
      const Vec2 dir = kSquareCorner[k + 1] - kSquareCorner[k];
      const Vec2 outward(dir[1], -dir[0]);
      for (int i = c[k] + 1; i < c[k + 1]; ++i) {
        const double x = OpenMesh::dot(position[i] - kSquareCorner[k], dir) - 0.5;
        position[i] += outward * (std::sqrt(std::max(0.0, radius * radius - x * x)) - (radius - sag));
      }
    }
    out.side_sagitta = sag;
  }
  // Outermost chords: sorted by start, longest first; drop those inside a kept one.
  std::sort(chords.begin(), chords.end(),
            [](const Chord& x, const Chord& y) { return x.lo != y.lo ? x.lo < y.lo : x.hi > y.hi; });
  int reach = -1;
  for (const Chord& ch : chords) {
    if (ch.hi <= reach) continue;  // nested (chords of a planar disk never cross)
    reach = ch.hi;
    ++out.bulged_chords;
    const Vec2 pa = position[ch.lo], pb = position[ch.hi % n];
    const double l2 = (pb - pa).norm();
    const int va = loop[ch.lo], vb = loop[ch.hi % n];
    const double l3 = (disk.point(disk.vertex_handle(vb)) - disk.point(disk.vertex_handle(va))).norm();
    const double area3 = region_area(disk, loop[ch.lo], loop[ch.lo + 1], ch.edge);
    const double target = l3 > 0 ? area3 * (l2 / l3) * (l2 / l3) : 0;
    const double h = std::clamp(1.5 * target / l2, 1e-3 * l2, 0.5 * l2);
    const double radius = (l2 * l2 / 4 + h * h) / (2 * h);
    const Vec2 dir = (kSquareCorner[ch.side + 1] - kSquareCorner[ch.side]);
    const Vec2 outward(dir[1], -dir[0]);
    for (int i = ch.lo + 1; i < ch.hi; ++i) {
      const double x = OpenMesh::dot(position[i] - pa, dir) - l2 / 2;
      const double y = std::sqrt(std::max(0.0, radius * radius - x * x)) - (radius - h);
      position[i] += outward * y;
    }
  }
}

}  // namespace

BoundaryMap map_boundary(const Mesh& disk, const std::vector<int>& boundary_loop, const std::vector<int>& input_vertex,
                         const BoundaryMapOptions& options) {
  if (input_vertex.size() != disk.n_vertices())
    fail("input_vertex has " + std::to_string(input_vertex.size()) + " entries for " +
         std::to_string(disk.n_vertices()) + " disk vertices");
  const int n = static_cast<int>(boundary_loop.size());
  const int need = options.shape == BoundaryShape::Square ? 4 : 3;
  if (n < need)
    fail("the boundary loop has " + std::to_string(n) + " vertices; the " +
         (options.shape == BoundaryShape::Square ? "square" : "circle") + " map needs at least " +
         std::to_string(need));
  // The stretch weighs faces by their 3D area and leaves degenerate ones out (stretch.h): a disk
  // of degenerate faces only has no stretch to minimize or to report.
  bool some_area = false;
  for (auto f : disk.faces()) {
    auto h = disk.halfedge_handle(f);
    const Vec3 a = disk.point(disk.from_vertex_handle(h)), b = disk.point(disk.to_vertex_handle(h));
    const Vec3 c = disk.point(disk.to_vertex_handle(disk.next_halfedge_handle(h)));
    if (!degenerate_in_3d(a, b, c)) {
      some_area = true;
      break;
    }
  }
  if (!some_area)
    fail("the disk has zero area (all its " + std::to_string(disk.n_faces()) +
         " triangles are degenerate): nothing to parameterize");
  BoundaryMap out;
  out.shape = options.shape;
  out.loop = oriented_loop(disk, boundary_loop, input_vertex);
  const std::vector<double> cum = arc_lengths(disk, out.loop);
  out.position.resize(n);
  if (options.shape == BoundaryShape::Circle) {
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * std::numbers::pi * cum[i] / cum[n];
      out.position[i] = Vec2(std::cos(angle), std::sin(angle));
    }
    return out;
  }
  const std::vector<int> c = square_corners(cum);
  for (int k = 0; k < 4; ++k) {
    out.corners.push_back(out.loop[c[k]]);
    const double side = cum[c[k + 1]] - cum[c[k]];
    for (int i = c[k]; i < c[k + 1]; ++i) {
      const double t = (cum[i] - cum[c[k]]) / side;
      out.position[i] = kSquareCorner[k] * (1 - t) + kSquareCorner[k + 1] * t;
    }
  }
  bulge(disk, out.loop, c, out.position, out, options);
  return out;
}

}  // namespace hcut
