// A UV map written to OBJ (v / vt / f v/vt, as the CLI contract writes it), read back, and its
// stretch recomputed by a second, deliberately independent implementation: the Jacobian from a
// 2x2 inverse, the metric tensor J^T J and its eigenvalues (Eigen), instead of S_s / S_t.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "param/disk_fixtures.h"
#include "param/stretch.h"
#include "param/stretch_minimizing.h"

namespace hcut {
namespace {

void write_obj(const std::string& path, const test::TestDisk& d, const std::vector<Vec2>& uv) {
  std::ofstream out(path);
  ASSERT_TRUE(out) << path;
  char line[160];
  // v per input vertex, in input order: each disk vertex's position lands on its input vertex.
  int n_input = 0;
  for (int iv : d.input_vertex) n_input = std::max(n_input, iv + 1);
  std::vector<Vec3> input(n_input);
  for (auto v : d.mesh.vertices()) input[d.input_vertex[v.idx()]] = d.mesh.point(v);
  for (const Vec3& p : input) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out << line;
  }
  for (const Vec2& t : uv) {
    std::snprintf(line, sizeof line, "vt %.17g %.17g\n", t[0], t[1]);
    out << line;
  }
  for (auto f : d.mesh.faces()) {
    out << "f";
    for (auto v : d.mesh.fv_range(f)) out << ' ' << d.input_vertex[v.idx()] + 1 << '/' << v.idx() + 1;
    out << '\n';
  }
}

struct ObjStretch {
  double l2 = 0, linf = 0;
  int flipped = 0;
};

ObjStretch stretch_from_obj(const std::string& path) {
  std::ifstream in(path);
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector2d> vt;
  std::vector<std::array<int, 6>> f;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      ss >> p.x() >> p.y() >> p.z();
      v.push_back(p);
    } else if (tag == "vt") {
      Eigen::Vector2d t;
      ss >> t.x() >> t.y();
      vt.push_back(t);
    } else if (tag == "f") {
      std::array<int, 6> idx{};
      char slash;
      for (int k = 0; k < 3; ++k) ss >> idx[2 * k] >> slash >> idx[2 * k + 1];
      f.push_back(idx);
    }
  }
  double sum_a2 = 0, sum_a3 = 0, weighted = 0, worst = 0;
  ObjStretch r;
  for (const auto& idx : f) {
    const Eigen::Vector3d q0 = v[idx[0] - 1], q1 = v[idx[2] - 1], q2 = v[idx[4] - 1];
    const Eigen::Vector2d p0 = vt[idx[1] - 1], p1 = vt[idx[3] - 1], p2 = vt[idx[5] - 1];
    Eigen::Matrix2d P;
    P << p1 - p0, p2 - p0;
    Eigen::Matrix<double, 3, 2> Q;
    Q << q1 - q0, q2 - q0;
    const double area2 = P.determinant() / 2;
    const double area3 = (q1 - q0).cross(q2 - q0).norm() / 2;
    const double longest = std::max({(q1 - q0).squaredNorm(), (q2 - q0).squaredNorm(), (q2 - q1).squaredNorm()});
    sum_a2 += std::abs(area2);
    if (area2 <= 0) {
      ++r.flipped;
      continue;
    }
    if (area3 <= 1e-12 * longest) continue;  // zero-area face: weight 0, out of Linf
    const Eigen::Matrix<double, 3, 2> J = Q * P.inverse();
    const Eigen::Matrix2d G = J.transpose() * J;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(G);
    const double gamma_max2 = eig.eigenvalues()(1), gamma_min2 = eig.eigenvalues()(0);
    weighted += (gamma_max2 + gamma_min2) / 2 * area3;
    sum_a3 += area3;
    worst = std::max(worst, std::sqrt(gamma_max2));
  }
  const double norm = std::sqrt(sum_a2 / sum_a3);
  r.l2 = r.flipped ? INFINITY : std::sqrt(weighted / sum_a3) * norm;
  r.linf = r.flipped ? INFINITY : worst * norm;
  return r;
}

void roundtrip(const test::TestDisk& d, BoundaryShape shape, const std::string& what) {
  ParamOptions o;
  o.boundary_map.shape = shape;
  const ParamResult r = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  // One file per case and process: ctest runs this file's tests in parallel processes, and a
  // shared name let one test remove or rewrite the file while another read it (a NaN re-read
  // stretch under ASan timing).
  std::string tag = what;
  for (char& ch : tag)
    if (ch == ' ') ch = '_';
  const std::string path =
      ::testing::TempDir() + "hcut_param_roundtrip_" + tag + "_" + std::to_string(::getpid()) + ".obj";
  write_obj(path, d, r.uv);
  const ObjStretch s = stretch_from_obj(path);
  std::remove(path.c_str());
  SCOPED_TRACE(what);
  EXPECT_EQ(s.flipped, r.stretch.flipped);
  EXPECT_NEAR(s.l2, r.stretch.l2, 1e-9);
  EXPECT_NEAR(s.linf, r.stretch.linf, 1e-9);
  std::printf("[ param    ] %-26s OBJ re-read L2 %.12f vs %.12f, Linf %.12f vs %.12f\n", what.c_str(), s.l2,
              r.stretch.l2, s.linf, r.stretch.linf);
}

TEST(ObjRoundTrip, IndependentStretchAgrees) {
  roundtrip(test::make_hemisphere(12, 40), BoundaryShape::Square, "hemisphere square");
  roundtrip(test::make_hemisphere(12, 40), BoundaryShape::Circle, "hemisphere circle");
  roundtrip(test::make_bumpy_grid(20), BoundaryShape::Square, "bumpy grid square");
  roundtrip(test::make_degenerate_grid(14), BoundaryShape::Circle, "degenerate grid circle");
}

TEST(ObjRoundTrip, CopiesOfInputVerticesShareOneV) {
  // A strip whose two ends are copies of the same input vertices (a cylinder cut open): the OBJ
  // has fewer v than vt, and the re-read stretch still agrees.
  test::TestDisk d = test::make_grid(12, 4, 1.0, 0.3, [](double x, double) { return 0.1 * std::sin(6 * x); });
  // Bend the strip into a cylinder: x -> angle; the last column coincides with the first.
  for (auto v : d.mesh.vertices()) {
    const Vec3 p = d.mesh.point(v);
    const double a = 2 * M_PI * p[0];
    d.mesh.set_point(v, Vec3(std::cos(a), std::sin(a), p[1]));
  }
  for (int j = 0; j <= 4; ++j) {
    const int last = j * 13 + 12;
    d.input_vertex[last] = j * 13;  // column 12 is column 0 of the input
  }
  // re-number the input so it is 0..n-1 without gaps
  std::vector<int> remap(d.input_vertex.size(), -1);
  int next = 0;
  for (int& iv : d.input_vertex) {
    if (remap[iv] < 0) remap[iv] = next++;
    iv = remap[iv];
  }
  roundtrip(d, BoundaryShape::Square, "cylinder cut open square");
}

}  // namespace
}  // namespace hcut
