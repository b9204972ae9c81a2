#include "param/mated_boundary.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "param/detail/stretch_descent.h"
#include "param/detail/stretch_reweighting.h"
#include "param/mean_value_weights.h"
#include "param/stretch.h"

namespace hcut {
namespace {

const Vec2 kCorner[5] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)};

double cross2(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }

// The boundary loop counter-clockwise in UV from corner 0, each loop edge's side and its length
// along that side, and which cut edge (class) it is a copy of.
struct LoopSides {
  std::vector<int> loop;
  std::array<int, 5> corner{};  // loop indices of the corners, corner[4] = n
  std::vector<int> side;        // per loop edge (loop[i], loop[i + 1])
  std::vector<double> length;   // per loop edge, along its side
  std::vector<int> cut_edge;    // per loop edge, its class
  int cut_edges = 0;
};

LoopSides loop_sides(const std::vector<int>& boundary_loop, const std::vector<int>& input_vertex,
                     const ParamResult& square) {
  const std::vector<Vec2>& uv = square.uv;
  LoopSides s;
  s.loop = boundary_loop;
  const int n = static_cast<int>(s.loop.size());
  double area = 0;
  for (int i = 0; i < n; ++i) area += cross2(uv[s.loop[i]], uv[s.loop[(i + 1) % n]]);
  if (area < 0) std::reverse(s.loop.begin(), s.loop.end());
  const auto start = std::find(s.loop.begin(), s.loop.end(), square.corners[0]);
  if (start == s.loop.end()) throw std::invalid_argument("mated boundary: a corner is not on the boundary loop");
  std::rotate(s.loop.begin(), start, s.loop.end());
  for (int k = 0; k < 4; ++k) {
    const auto it = std::find(s.loop.begin(), s.loop.end(), square.corners[k]);
    if (it == s.loop.end()) throw std::invalid_argument("mated boundary: a corner is not on the boundary loop");
    s.corner[k] = static_cast<int>(it - s.loop.begin());
  }
  s.corner[4] = n;
  for (int k = 0; k < 4; ++k)
    if (!(s.corner[k] < s.corner[k + 1]))
      throw std::invalid_argument("mated boundary: the corners are not in loop order");
  s.side.resize(n), s.length.resize(n), s.cut_edge.resize(n);
  std::map<std::pair<int, int>, int> class_of;
  for (int k = 0; k < 4; ++k) {
    const Vec2 dir = kCorner[k + 1] - kCorner[k];
    auto coord = [&](int i) {
      if (i == s.corner[k]) return 0.0;
      if (i == s.corner[k + 1]) return 1.0;
      return OpenMesh::dot(uv[s.loop[i]] - kCorner[k], dir);
    };
    for (int i = s.corner[k]; i < s.corner[k + 1]; ++i) {
      s.side[i] = k;
      s.length[i] = coord(i + 1) - coord(i);
      const int a = input_vertex[s.loop[i]], b = input_vertex[s.loop[(i + 1) % n]];
      const auto [it, fresh] = class_of.try_emplace({std::min(a, b), std::max(a, b)}, s.cut_edges);
      if (fresh) ++s.cut_edges;
      s.cut_edge[i] = it->second;
    }
  }
  return s;
}

// Largest ratio of the two copies' lengths over the cut edges with two copies (lengths below
// `floor` count as `floor`), and how many such edges there are.
std::pair<double, int> mate_ratio(const LoopSides& s, double floor) {
  std::vector<std::vector<double>> copies(s.cut_edges);
  for (std::size_t i = 0; i < s.length.size(); ++i) copies[s.cut_edge[i]].push_back(std::max(s.length[i], floor));
  double worst = 1;
  int pairs = 0;
  for (const auto& c : copies)
    if (c.size() == 2) {
      ++pairs;
      worst = std::max(worst, std::max(c[0], c[1]) / std::min(c[0], c[1]));
    }
  return {worst, pairs};
}

// The lengths l_c = t_c exp(-sum_k lambda_k n_kc) whose sides sum to 1 (the header): Newton's
// method on the convex dual phi(lambda) = sum_c l_c(lambda) + sum_k lambda_k, whose gradient is
// 1 - (side sums). Empty when it does not converge (no positive solution).
std::vector<double> matched_lengths(const std::vector<double>& target, const std::vector<std::array<int, 4>>& count) {
  const std::size_t m = target.size();
  Eigen::Vector4d lambda = Eigen::Vector4d::Zero();
  auto lengths = [&](const Eigen::Vector4d& l) {
    std::vector<double> out(m);
    for (std::size_t c = 0; c < m; ++c) {
      double e = 0;
      for (int k = 0; k < 4; ++k) e += l[k] * count[c][k];
      out[c] = target[c] * std::exp(-e);
    }
    return out;
  };
  auto dual = [&](const Eigen::Vector4d& l) {
    double phi = l.sum();
    for (double x : lengths(l)) phi += x;
    return phi;
  };
  for (int iteration = 0; iteration < 200; ++iteration) {
    const std::vector<double> len = lengths(lambda);
    Eigen::Vector4d sums = Eigen::Vector4d::Zero();
    Eigen::Matrix4d hessian = Eigen::Matrix4d::Zero();
    for (std::size_t c = 0; c < m; ++c)
      for (int k = 0; k < 4; ++k) {
        sums[k] += count[c][k] * len[c];
        for (int j = 0; j < 4; ++j) hessian(k, j) += count[c][k] * count[c][j] * len[c];
      }
    const Eigen::Vector4d gradient = Eigen::Vector4d::Ones() - sums;
    if (!gradient.allFinite()) return {};
    if (gradient.cwiseAbs().maxCoeff() < 1e-13) return len;
    hessian += 1e-14 * (hessian.trace() + 1) * Eigen::Matrix4d::Identity();
    const Eigen::Vector4d step = -hessian.ldlt().solve(gradient);
    if (!step.allFinite()) return {};
    const double phi0 = dual(lambda), slope = gradient.dot(step);
    double t = 1;
    while (t > 1e-12 && !(dual(lambda + t * step) <= phi0 + 1e-4 * t * slope)) t /= 2;
    // Stalled: the dual's round-off hides what is left; close enough when the side sums are
    // 1 up to 1e-9 (the last edge of each side takes the rest).
    if (!(t > 1e-12)) return gradient.cwiseAbs().maxCoeff() < 1e-9 ? len : std::vector<double>{};
    lambda += t * step;
  }
  const std::vector<double> len = lengths(lambda);
  for (int k = 0; k < 4; ++k) {
    double sum = 0;
    for (std::size_t c = 0; c < m; ++c) sum += count[c][k] * len[c];
    if (!(std::abs(sum - 1) < 1e-9)) return {};
  }
  return len;
}

// The interior mapped on the fixed boundary `position` (the header's last steps), from the
// mean-value weights of the input map's UVs (from_input_map) or of the surface.
ParamResult map_interior(const Mesh& disk, const std::vector<int>& loop, const std::vector<Vec2>& position,
                         const ParamResult& square, bool from_input_map, const MatedBoundaryOptions& options,
                         const Progress& progress) {
  ParamResult best;
  best.shape = BoundaryShape::Square;
  best.corners = square.corners;
  best.bulged_chords = square.bulged_chords;
  best.boundary_optimized = square.boundary_optimized;
  std::vector<double> w;
  if (from_input_map) {
    Mesh flat = disk;
    for (auto v : flat.vertices()) flat.set_point(v, Vec3(square.uv[v.idx()][0], square.uv[v.idx()][1], 0));
    w = mean_value_weights(flat);
  } else {
    w = mean_value_weights(disk);
  }
  FixedBoundarySolver solver(disk, loop, position, options.solver);
  best.uv = solver.solve(w);
  best.stretch = compute_stretch(disk, best.uv);
  best.l2_history.push_back(best.stretch.l2);
  if (best.stretch.flipped > 0) return best;
  detail::run_stretch_reweighting(disk, solver, w, options.eta, options.max_iterations, progress, best);
  if (options.descent_iterations > 0) {
    using detail::VertexFreedom;
    std::vector<VertexFreedom> freedom(disk.n_vertices(), VertexFreedom::Free);
    for (auto v : disk.vertices())
      if (disk.is_isolated(v)) freedom[v.idx()] = VertexFreedom::Fixed;
    for (int v : loop) freedom[v] = VertexFreedom::Fixed;
    detail::StretchDescentOptions descent;
    descent.max_iterations = options.descent_iterations;
    best.descent_iterations = detail::descend_stretch(disk, freedom, best.uv, descent, progress).iterations;
  }
  best.stretch = compute_stretch(disk, best.uv);
  best.l2_history.push_back(best.stretch.l2);
  return best;
}

}  // namespace

MatedBoundaryResult mate_cut_edge_lengths(const Mesh& disk, const std::vector<int>& boundary_loop,
                                          const std::vector<int>& input_vertex, const ParamResult& square,
                                          const MatedBoundaryOptions& options, const Progress& progress) {
  if (square.shape != BoundaryShape::Square || square.corners.size() != 4)
    throw std::invalid_argument("mated boundary: needs a square map (4 corners)");
  if (square.uv.size() != disk.n_vertices() || input_vertex.size() != disk.n_vertices())
    throw std::invalid_argument("mated boundary: uv and input_vertex need one entry per disk vertex");
  if (boundary_loop.size() < 4) throw std::invalid_argument("mated boundary: the loop has fewer than 4 vertices");
  progress.poll();
  MatedBoundaryResult r;
  r.param = square;
  const LoopSides s = loop_sides(boundary_loop, input_vertex, square);
  const int n = static_cast<int>(s.loop.size());

  std::tie(r.ratio_before, r.mated_edges) = mate_ratio(s, 1e-12);
  r.ratio_after = r.ratio_before;
  // Each loop edge's length variable: its cut edge's, shared by both copies; when that has no
  // solution, the first, then also the last edge of each side gets a variable of its own (each
  // side then has a free length of its own, so the side sums can always be met).
  std::array<int, 4> per_side{};
  for (int i = 0; i < n; ++i) ++per_side[s.side[i]];
  std::vector<double> len;
  std::vector<int> variable;
  for (int relaxation = 0; relaxation < 3 && len.empty(); ++relaxation) {
    variable = s.cut_edge;
    int variables = s.cut_edges;
    r.unmated_edges = 0;
    for (int k = 0; k < 4; ++k) {
      const int first = s.corner[k], last = s.corner[k + 1] - 1;
      if (relaxation >= 1) variable[first] = variables++, ++r.unmated_edges;
      if (relaxation == 2 && last != first) variable[last] = variables++, ++r.unmated_edges;
    }
    // Targets: the mean of the variable's copies, a copy that is not strictly forward along its
    // side counted as a small share of its side.
    std::vector<double> target(variables, 0);
    std::vector<std::array<int, 4>> count(variables, std::array<int, 4>{});
    for (int i = 0; i < n; ++i) {
      const double floor = 1e-2 / per_side[s.side[i]];
      target[variable[i]] += std::max(s.length[i], floor);
      ++count[variable[i]][s.side[i]];
    }
    for (int c = 0; c < variables; ++c) target[c] /= count[c][0] + count[c][1] + count[c][2] + count[c][3];
    len = matched_lengths(target, count);
  }
  if (len.empty()) return r;

  // The boundary by those lengths; a lifted vertex (off its side's line) keeps its outward offset.
  std::vector<Vec2> position(n);
  for (int k = 0; k < 4; ++k) {
    const Vec2 dir = kCorner[k + 1] - kCorner[k], outward(dir[1], -dir[0]);
    const int fixed_axis = k % 2 == 0 ? 1 : 0;
    double x = 0;
    for (int i = s.corner[k]; i < s.corner[k + 1]; ++i) {
      Vec2 p = kCorner[k] + dir * x;
      p[fixed_axis] = kCorner[k][fixed_axis];
      if (i != s.corner[k] && !options.straight_sides) {
        const double offset = OpenMesh::dot(square.uv[s.loop[i]] - kCorner[k], outward);
        if (std::abs(offset) > 1e-12) p += outward * offset;
      }
      position[i] = p;
      x += len[variable[i]];
    }
  }

  // Two starts, the better kept: Floater's weights of the input map itself (its UVs as the points;
  // they reproduce that map on its own boundary, so the new map is the input map with the boundary
  // moved), and the mean-value weights of the surface (a map on the new boundary from scratch).
  ParamResult best;
  bool found = false;
  for (const bool from_input_map : {true, false}) {
    ParamResult p = map_interior(disk, s.loop, position, square, from_input_map, options, progress);
    if (p.stretch.flipped == 0 && (!found || p.stretch.l2 < best.stretch.l2)) best = std::move(p), found = true;
  }
  if (!found) return r;
  r.param = std::move(best);
  r.mated = true;
  r.ratio_after = mate_ratio(loop_sides(boundary_loop, input_vertex, r.param), 1e-12).first;
  return r;
}

}  // namespace hcut
