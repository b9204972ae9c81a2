// bench_isolines MESH... [--sources V,V,...] [--isolines N] [--view-px P] [--scale S]
//
// Item 3 of issue 15: do the viewer's isolines differ visibly from the exact ones? The viewer
// draws isolines in the fragment shader from the vertex distances interpolated linearly over each
// face; the exact isolines (geodesic_isolines) cross each edge where the exact distance along it,
// read from the windows, equals the value. Both are straight inside a face between their edge
// crossings, so they differ by how far the two crossings on an edge lie apart, and, since the
// geodesic distance has unit gradient, a crossing moves by about the distance error there. Per edge
// that an isoline crosses (N isolines evenly spaced up to the largest distance, as the viewer's
// default), this prints the largest error of the linear interpolation along the edge, and that of
// the same with one more sample, the exact distance at the edge's midpoint (what EdgeSummary
// holds): in pixels of a picture S times supersampled in which the model's bounding-box diagonal
// spans P pixels at 1x (the viewer's Fit frames the bounding sphere in the view's height).
//
// The viewer now draws the exact isolines themselves when it has them: gathered while the exact
// field propagates without being kept (compute_geodesic_with_isolines), stored as float segments
// (isoline_set.h). A second table (--drawn) compares those, as drawn, with geodesic_isolines on the
// whole field, point by point, for the viewer's values (k * M / N, k = 1..N+1, M the exact field's
// largest distance, gathered from the windows near the approximate field's values:
// compute_geodesic_with_spaced_isolines), and how far the values sit from k * M / N (0 unless the
// approximate estimate was too far off).
// With the viewer built, the --drawn table also compares the UV views' isolines: the same drawn
// isolines mapped into the crossing method's square map as the viewer maps them (float barycentric
// ends through the float corner UVs: isoline_uv_segments, ParamDisplay), against the whole field's
// chords through the map's double UVs, in pixels of a picture S times supersampled in which the
// map's box spans P pixels at 1x.
// --time M: on mesh M, the geodesic without the field alone and with the crossings of the N + 1
// values, best of 3 each, alternating.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "geodesic/exact_geodesic.h"
#include "geodesic/isolines.h"
#include "mesh/mesh_connectivity.h"
#include "mesh/mesh_io.h"
#if HCUT_BENCH_UV
#include "pipeline/pipeline.h"
#include "viewer/isoline_set.h"
#include "viewer/scene_data.h"
#endif

using namespace hcut;

namespace {

struct Errors {
  std::vector<double> linear, with_midpoint;  // per crossed edge, in mesh units
  int edges_crossed = 0;
  int extra_crossings = 0;  // crossed by an exact isoline where the linear one does not cross (or back)
};

// The exact and interpolated distances along edge e at K + 1 points, the largest differences.
void edge_errors(const GeodesicField& f, int e, double spacing, int n_iso, Errors& out) {
  const double L = f.edge_length[e];
  const double da = f.vertex_distance[f.edge_vertex[2 * e]], db = f.vertex_distance[f.edge_vertex[2 * e + 1]];
  if (!std::isfinite(da) || !std::isfinite(db)) return;
  constexpr int K = 64;
  double d[K + 1];
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k <= K; ++k) {
    d[k] = f.distance_on_edge(e, L * k / K);
    lo = std::min(lo, d[k]), hi = std::max(hi, d[k]);
  }
  // Crossed: some isovalue c = i * spacing (1 <= i < n_iso) lies within the exact or linear range.
  const double llo = std::min(da, db), lhi = std::max(da, db);
  const double rlo = std::min(lo, llo), rhi = std::max(hi, lhi);
  const int i0 = std::max(1, int(std::ceil(rlo / spacing))), i1 = std::min(n_iso - 1, int(std::floor(rhi / spacing)));
  if (i0 > i1) return;
  ++out.edges_crossed;
  // Where one curve crosses the edge at value c, how far the other one's function is from c there:
  // with unit gradient, how far apart the two curves pass (perpendicular to them).
  const double dm = d[K / 2];
  auto lin = [&](double t) { return da + t * (db - da); };
  auto mid = [&](double t) { return t <= 0.5 ? da + 2 * t * (dm - da) : dm + (2 * t - 1) * (db - dm); };
  auto exact_at = [&](double t) { return f.distance_on_edge(e, L * t); };
  double worst_lin = 0, worst_mid = 0;
  for (int i = i0; i <= i1; ++i) {
    const double c = i * spacing;
    int exact = 0;
    for (int k = 0; k < K; ++k) {
      if ((d[k] < c) == (d[k + 1] < c)) continue;
      ++exact;
      double a = double(k) / K, b = double(k + 1) / K;  // bisect the exact crossing
      const bool rising = d[k] < c;
      for (int it = 0; it < 40; ++it) {
        const double m = 0.5 * (a + b);
        ((exact_at(m) < c) == rising ? a : b) = m;
      }
      const double t = 0.5 * (a + b);
      worst_lin = std::max(worst_lin, std::fabs(lin(t) - c));
      worst_mid = std::max(worst_mid, std::fabs(mid(t) - c));
    }
    const int linear = (da < c) != (db < c);
    if (linear) {
      const double t = (c - da) / (db - da);
      worst_lin = std::max(worst_lin, std::fabs(exact_at(t) - c));
    }
    for (int half = 0; half < 2; ++half) {  // the midpoint variant's crossings
      const double u0 = half ? dm : da, u1 = half ? db : dm;
      if ((u0 < c) == (u1 < c)) continue;
      const double t = 0.5 * (half + (c - u0) / (u1 - u0));
      worst_mid = std::max(worst_mid, std::fabs(exact_at(t) - c));
    }
    if (exact != linear) ++out.extra_crossings;
  }
  out.linear.push_back(worst_lin);
  out.with_midpoint.push_back(worst_mid);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

int count_above(const std::vector<double>& v, double t) {
  return int(std::count_if(v.begin(), v.end(), [&](double x) { return x > t; }));
}

double largest(const GeodesicField& f) {
  double maxd = 0;
  for (const double d : f.vertex_distance)
    if (std::isfinite(d)) maxd = std::max(maxd, d);
  return maxd;
}

// The drawn (no-field, float) isolines against geodesic_isolines on the whole field: the largest
// point distance in mesh units, or +inf when the polylines differ in number or length.
double drawn_gap(const Mesh& mesh, const GeodesicField& whole, const GeodesicWithIsolines& drawn,
                 const std::vector<double>& values, long& points) {
  double worst = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto want = geodesic_isolines(mesh, whole, values[k]);
    const auto& have = drawn.lines[k];
    if (want.size() != have.size()) return INFINITY;
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (want[i].size() != have[i].size()) return INFINITY;
      for (std::size_t j = 0; j < want[i].size(); ++j) {
        const Vec3 p = have[i][j];
        const Vec3 as_drawn{double(float(p[0])), double(float(p[1])), double(float(p[2]))};  // the GPU copy
        worst = std::max(worst, (as_drawn - want[i][j]).norm());
        ++points;
      }
    }
  }
  return worst;
}

#if HCUT_BENCH_UV
// The UV views' isolines as drawn against the exact ones: the largest distance in pixels (the map's
// box spanning view_px * scale), +inf when the segments differ in number. `drawn` are the isolines
// gathered without the field (the viewer's), `values` their values.
double uv_gap(const std::string& path, const Mesh& mesh, const MeshConnectivity& c, int source, int n_iso,
              const GeodesicWithIsolines& drawn, double view_px, double scale) {
  PipelineOptions po;
  po.source = source;
  po.run_gu2002 = false;
  po.run_crossing = true;
  po.param_square = true;
  po.param_circle = false;
  const PipelineResult r = run_pipeline(mesh, po);
  const MethodResult* m = r.method(CutMethod::Crossing);
  if (!m || !m->square) return INFINITY;
  // The viewer's path: float segments and the map's float corner UVs.
  const auto model = view::make_model_data(path, mesh, {});
  view::SceneData scene;
  view::fill_from_result(*model, std::make_shared<const PipelineResult>(r), scene);
  const view::ParamDisplay& p = *scene.crossing->square;
  const auto display = view::make_isoline_display(source, n_iso, drawn.range, drawn.lines, drawn.chords, 0);
  const std::vector<glm::vec2> have = view::isoline_uv_segments(*display, p.corner_uv);
  // The exact path: the whole field's chords through the double UVs of each input face's corners
  // (disk face f is pipeline mesh face f, input face r.input_face[f]; its corners are the disk
  // vertices split from the mesh face's corners).
  const GeodesicWithIsolines whole = compute_geodesic_with_isolines(mesh, c, source, drawn.values);
  const Mesh& dm = m->disk.mesh;
  auto input_vertex = [&](int v) { return r.input_vertex.empty() ? v : r.input_vertex[v]; };
  std::vector<std::array<Vec2, 3>> corner_uv(mesh.n_faces(), {Vec2(0, 0), Vec2(0, 0), Vec2(0, 0)});
  for (int f = 0; f < int(dm.n_faces()); ++f) {
    const int F = r.input_face.empty() ? f : r.input_face[f];
    std::array<int, 3> in{}, mv{}, dv{};
    int k = 0;
    for (const auto v : mesh.fv_range(mesh.face_handle(F))) in[k++] = v.idx();
    k = 0;
    for (const auto v : r.mesh.fv_range(r.mesh.face_handle(f))) mv[k++] = v.idx();
    k = 0;
    for (const auto v : dm.fv_range(dm.face_handle(f))) dv[k++] = v.idx();
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int d = 0; d < 3; ++d)
          if (input_vertex(mv[b]) == in[a] && m->disk.input_vertex[dv[d]] == mv[b])
            corner_uv[F][a] = m->square->uv[dv[d]];
  }
  std::vector<Vec2> want;
  for (const auto& value : whole.chords)
    for (const auto& line : value)
      for (const IsolineChord& ch : line) {
        const auto& uv = corner_uv[ch.face];
        for (int end = 0; end < 2; ++end)
          want.push_back(ch.bary[end][0] * uv[0] + ch.bary[end][1] * uv[1] + ch.bary[end][2] * uv[2]);
      }
  if (want.size() != have.size()) return INFINITY;
  double worst = 0;
  for (std::size_t i = 0; i < want.size(); ++i)
    worst = std::max(worst, std::hypot(double(have[i].x) - want[i][0], double(have[i].y) - want[i][1]));
  const double side = std::max(p.uv_hi.x - p.uv_lo.x, p.uv_hi.y - p.uv_lo.y);
  return worst / (side / (view_px * scale));
}
#endif

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void time_crossings(const std::string& path, int source, int n_iso) {
  const Mesh mesh = load_mesh(path);
  const MeshConnectivity c = build_mesh_connectivity(mesh);
  ExactGeodesicOptions fast;
  fast.keep_field = false;
  fast.merge_tolerance = 1e-4;
  const double range = largest(compute_exact_geodesic(mesh, c, source, fast));
  ExactGeodesicOptions o;
  o.keep_field = false;
  double plain = 1e300, with = 1e300;
  std::size_t segments = 0;
  for (int round = 0; round < 3; ++round) {
    auto t0 = std::chrono::steady_clock::now();
    const GeodesicField f = compute_exact_geodesic(mesh, c, source, o);
    plain = std::min(plain, seconds(t0));
    t0 = std::chrono::steady_clock::now();
    const GeodesicWithIsolines g = compute_geodesic_with_spaced_isolines(mesh, c, source, n_iso, range, 5e-3, o);
    with = std::min(with, seconds(t0));
    segments = 0;
    for (const auto& v : g.lines)
      for (const auto& l : v) segments += l.size() - 1;
  }
  std::printf(
      "%s: %zu faces, v_s %d, %d values: geodesic without the field %.3f s, with the crossings %.3f s "
      "(+%.1f%%), %zu segments\n",
      path.c_str(), mesh.n_faces(), source, n_iso + 1, plain, with, 100.0 * (with - plain) / plain, segments);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> meshes;
  std::vector<int> sources{0};
  int n_iso = 20;
  double view_px = 550, scale = 4;
  bool drawn = false;
  std::string time_mesh;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_isolines: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--sources") {
      sources.clear();
      const std::string s = next();
      for (std::size_t p = 0; p < s.size();) {
        const std::size_t q = s.find(',', p);
        sources.push_back(std::stoi(s.substr(p, q - p)));
        p = q == std::string::npos ? s.size() : q + 1;
      }
    } else if (a == "--isolines") {
      n_iso = std::stoi(next());
    } else if (a == "--view-px") {
      view_px = std::stod(next());
    } else if (a == "--scale") {
      scale = std::stod(next());
    } else if (a == "--drawn") {
      drawn = true;
    } else if (a == "--time") {
      time_mesh = next();
    } else {
      meshes.push_back(a);
    }
  }
  if (!time_mesh.empty()) {
    time_crossings(time_mesh, sources.front(), n_iso);
    if (meshes.empty()) return 0;
  }
  if (meshes.empty()) {
    std::fprintf(stderr,
                 "usage: bench_isolines MESH... [--sources V,...] [--isolines N] [--view-px P] [--scale S] [--drawn]"
                 " [--time MESH]\n");
    return 2;
  }
  if (drawn) {
    std::printf(
        "| model | faces | v_s | points | drawn vs exact: max px | values vs exact range: max px |%s\n"
        "|---|---|---|---|---|---|%s\n",
        HCUT_BENCH_UV ? " UV (crossing, square): max px |" : "", HCUT_BENCH_UV ? "---|" : "");
    for (const std::string& path : meshes) {
      const Mesh mesh = load_mesh(path);
      const MeshConnectivity c = build_mesh_connectivity(mesh);
      Vec3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
      for (const auto v : mesh.vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
      const double px = (hi - lo).norm() / (view_px * scale);
      for (const int s : sources) {
        if (s >= int(mesh.n_vertices())) continue;
        ExactGeodesicOptions fast;
        fast.keep_field = false;
        fast.merge_tolerance = 1e-4;
        const double range = largest(compute_exact_geodesic(mesh, c, s, fast));
        const GeodesicField whole = compute_exact_geodesic(mesh, c, s);
        ExactGeodesicOptions o;
        o.keep_field = false;
        const GeodesicWithIsolines g = compute_geodesic_with_spaced_isolines(mesh, c, s, n_iso, range, 5e-3, o);
        long points = 0;
        const double gap = drawn_gap(mesh, whole, g, g.values, points);
        // With unit gradient an isovalue moved by dv moves its isoline by dv: the values against
        // k * max / N on the exact field's own range (0 unless the estimate was too far off).
        const double shift = std::fabs(g.range - largest(whole)) * (n_iso + 1) / n_iso;
        std::printf("| %s | %zu | %d | %ld | %.5f | %.2f |", path.substr(path.find_last_of('/') + 1).c_str(),
                    mesh.n_faces(), s, points, gap / px, shift / px);
#if HCUT_BENCH_UV
        std::printf(" %.5f |", uv_gap(path, mesh, c, s, n_iso, g, view_px, scale));
#endif
        std::printf("\n");
      }
    }
    return 0;
  }
  std::printf(
      "| model | faces | v_s | edges crossed | linear: max px | p99 px | edges > 1 px | crossings differ |"
      " + midpoint: max px | p99 px | edges > 1 px |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : meshes) {
    const Mesh mesh = load_mesh(path);
    Vec3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
    for (const auto v : mesh.vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
    const double px = (hi - lo).norm() / (view_px * scale);
    for (const int s : sources) {
      if (s >= int(mesh.n_vertices())) continue;
      const GeodesicField f = compute_exact_geodesic(mesh, s);
      double maxd = 0;
      for (const double d : f.vertex_distance)
        if (std::isfinite(d)) maxd = std::max(maxd, d);
      Errors err;
      for (int e = 0; e < int(f.n_edges()); ++e) edge_errors(f, e, maxd / n_iso, n_iso, err);
      std::printf("| %s | %zu | %d | %d | %.2f | %.2f | %d | %d | %.2f | %.2f | %d |\n",
                  path.substr(path.find_last_of('/') + 1).c_str(), mesh.n_faces(), s, err.edges_crossed,
                  quantile(err.linear, 1.0) / px, quantile(err.linear, 0.99) / px, count_above(err.linear, px),
                  err.extra_crossings, quantile(err.with_midpoint, 1.0) / px, quantile(err.with_midpoint, 0.99) / px,
                  count_above(err.with_midpoint, px));
    }
  }
  return 0;
}
