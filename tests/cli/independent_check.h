// Independent re-implementations used by the CLI tests to check hcut's output without any of
// hcut's code: a plain OFF/OBJ reader, the opening of a mesh along an edge list, and Sander's
// stretch recomputed from an OBJ with UVs.
#pragma once

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace indep {

struct Tri {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
};

// Triangle-only OFF reader (comments allowed).
inline bool read_off(const std::string& path, Tri& m) {
  std::ifstream in(path);
  std::string tok;
  auto next = [&](std::string& t) {
    while (in >> t) {
      if (t[0] == '#') {
        std::getline(in, t);
        continue;
      }
      return true;
    }
    return false;
  };
  if (!next(tok) || tok.find("OFF") == std::string::npos) return false;
  std::string a, b, c;
  next(a), next(b), next(c);
  const int nv = std::stoi(a), nf = std::stoi(b);
  m.v.resize(nv);
  for (auto& p : m.v)
    for (double& x : p) {
      next(tok);
      x = std::stod(tok);
    }
  for (int i = 0; i < nf; ++i) {
    next(tok);
    if (std::stoi(tok) != 3) return false;
    std::array<int, 3> t{};
    for (int& x : t) {
      next(tok);
      x = std::stoi(tok);
    }
    m.f.push_back(t);
  }
  return true;
}

struct OpenResult {
  int vertices = 0, edges = 0, faces = 0, euler = 0, boundary_loops = 0, components = 0;
};

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { return p[x] == x ? x : p[x] = find(p[x]); }
  void unite(int a, int b) { p[find(a)] = find(b); }
};

// Opens the triangle mesh along `cut` (vertex pairs) and counts the result.
inline OpenResult open_along(const Tri& m, const std::vector<std::array<int, 2>>& cut) {
  const int nf = static_cast<int>(m.f.size());
  std::set<std::pair<int, int>> cutset;
  for (auto e : cut) cutset.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      int a = m.f[f][k], b = m.f[f][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  // corner id = 3 f + k
  auto corner = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (m.f[f][k] == v) return 3 * f + k;
    return -1;
  };
  UnionFind corners(3 * nf), faces(nf);
  OpenResult r;
  std::vector<std::pair<int, int>> boundary_sides;  // (corner a, corner b) of each boundary side
  for (const auto& [e, fs] : edge_faces) {
    const bool open = fs.size() != 2 || cutset.count(e);
    r.edges += fs.size() == 2 && open ? 2 : 1;
    if (!open) {
      corners.unite(corner(fs[0], e.first), corner(fs[1], e.first));
      corners.unite(corner(fs[0], e.second), corner(fs[1], e.second));
      faces.unite(fs[0], fs[1]);
    } else {
      for (int f : fs) boundary_sides.push_back({corner(f, e.first), corner(f, e.second)});
    }
  }
  std::set<int> vclasses, fclasses;
  for (int c = 0; c < 3 * nf; ++c) vclasses.insert(corners.find(c));
  for (int f = 0; f < nf; ++f) fclasses.insert(faces.find(f));
  r.vertices = static_cast<int>(vclasses.size());
  r.faces = nf;
  r.euler = r.vertices - r.edges + r.faces;
  r.components = static_cast<int>(fclasses.size());
  // Boundary loops: components of the graph whose nodes are vertex classes on boundary sides.
  UnionFind loops(3 * nf);
  std::set<int> on_boundary;
  for (auto [a, b] : boundary_sides) {
    loops.unite(corners.find(a), corners.find(b));
    on_boundary.insert(corners.find(a));
  }
  std::set<int> loop_ids;
  for (int c : on_boundary) loop_ids.insert(loops.find(c));
  r.boundary_loops = static_cast<int>(loop_ids.size());
  return r;
}

struct ObjUV {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::array<int, 3>> fv, ft;
};

inline bool read_obj_uv(const std::string& path, ObjUV& o) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      ls >> p[0] >> p[1] >> p[2];
      o.v.push_back(p);
    } else if (tag == "vt") {
      std::array<double, 2> t{};
      ls >> t[0] >> t[1];
      o.vt.push_back(t);
    } else if (tag == "f") {
      std::array<int, 3> a{}, b{};
      for (int k = 0; k < 3; ++k) {
        std::string c;
        ls >> c;
        const auto slash = c.find('/');
        if (slash == std::string::npos) return false;
        a[k] = std::stoi(c.substr(0, slash)) - 1;
        b[k] = std::stoi(c.substr(slash + 1)) - 1;
      }
      o.fv.push_back(a);
      o.ft.push_back(b);
    }
  }
  return true;
}

struct Stretch {
  double l2 = 0, linf = 0;
  int flipped = 0;
};

// Sander et al. 2001, normalized by sqrt(sum A2D / sum A3D) (NOTES.md §1).
inline Stretch stretch_of(const ObjUV& o) {
  double sum_l2 = 0, sum_a3 = 0, sum_a2 = 0, max_g = 0;
  Stretch s;
  for (std::size_t f = 0; f < o.fv.size(); ++f) {
    const auto& q1 = o.v[o.fv[f][0]];
    const auto& q2 = o.v[o.fv[f][1]];
    const auto& q3 = o.v[o.fv[f][2]];
    const double s1 = o.vt[o.ft[f][0]][0], t1 = o.vt[o.ft[f][0]][1];
    const double s2 = o.vt[o.ft[f][1]][0], t2 = o.vt[o.ft[f][1]][1];
    const double s3 = o.vt[o.ft[f][2]][0], t3 = o.vt[o.ft[f][2]][1];
    const double A = ((s2 - s1) * (t3 - t1) - (s3 - s1) * (t2 - t1)) / 2;
    double Ss[3], St[3];
    for (int k = 0; k < 3; ++k) {
      Ss[k] = (q1[k] * (t2 - t3) + q2[k] * (t3 - t1) + q3[k] * (t1 - t2)) / (2 * A);
      St[k] = (q1[k] * (s3 - s2) + q2[k] * (s1 - s3) + q3[k] * (s2 - s1)) / (2 * A);
    }
    const double a = Ss[0] * Ss[0] + Ss[1] * Ss[1] + Ss[2] * Ss[2];
    const double b = Ss[0] * St[0] + Ss[1] * St[1] + Ss[2] * St[2];
    const double c = St[0] * St[0] + St[1] * St[1] + St[2] * St[2];
    double e[3] = {q2[0] - q1[0], q2[1] - q1[1], q2[2] - q1[2]};
    double g[3] = {q3[0] - q1[0], q3[1] - q1[1], q3[2] - q1[2]};
    const double cx = e[1] * g[2] - e[2] * g[1], cy = e[2] * g[0] - e[0] * g[2], cz = e[0] * g[1] - e[1] * g[0];
    const double a3 = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    if (A <= 0) ++s.flipped;
    sum_l2 += (a + c) / 2 * a3;
    sum_a3 += a3;
    sum_a2 += std::fabs(A);
    if (a3 > 0) max_g = std::max(max_g, std::sqrt(((a + c) + std::sqrt((a - c) * (a - c) + 4 * b * b)) / 2));
  }
  const double norm = std::sqrt(sum_a2 / sum_a3);
  s.l2 = std::sqrt(sum_l2 / sum_a3) * norm;
  s.linf = max_g * norm;
  return s;
}

}  // namespace indep
