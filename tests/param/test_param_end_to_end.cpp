// End to end on the shared closed models: exact geodesic -> peeling cut (gu2002 and crossing) ->
// loop shortening -> cut_open -> stretch-minimizing parameterization on both boundaries. No
// triangle may flip (Tutte/Floater with a convex boundary and positive weights).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cut/classify_edges.h"
#include "cut/cut_open.h"
#include "cut/peel_cut.h"
#include "cut/shorten_cut.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/mesh_io.h"
#include "param/stretch.h"
#include "param/stretch_minimizing.h"
#include "support/shared_models.h"

namespace hcut {
namespace {

void check_model(const std::string& file) {
  const std::filesystem::path path = test_support::shared_models_dir() / file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared models not found: " << path;
  const Mesh mesh = load_mesh(path.string());
  for (int source : {0, static_cast<int>(mesh.n_vertices() / 2)}) {
    const GeodesicField field = compute_exact_geodesic(mesh, source);
    std::vector<double> key(mesh.n_edges());
    for (size_t e = 0; e < key.size(); ++e) key[e] = field.edge_midpoint_distance(static_cast<int>(e));
    const EdgeClasses classes = classify_edges(mesh, field);
    for (bool crossing : {false, true}) {
      const CutGraph peeled = crossing ? cut_crossing(mesh, key, classes, source) : cut_gu2002(mesh, key, source);
      const CutGraph cut = shorten_cut(mesh, peeled, field.vertex_distance).cut;
      const DiskMesh disk = cut_open(mesh, cut);
      for (BoundaryShape shape : {BoundaryShape::Square, BoundaryShape::Circle}) {
        ParamOptions o;
        o.boundary_map.shape = shape;
        const ParamResult r = parameterize_stretch_minimizing(disk.mesh, disk.boundary_loop, disk.input_vertex, o);
        const char* sname = shape == BoundaryShape::Square ? "square" : "circle";
        SCOPED_TRACE(file + " source " + std::to_string(source) + (crossing ? " crossing " : " gu2002 ") + sname);
        EXPECT_EQ(r.stretch.flipped, 0);
        EXPECT_TRUE(std::isfinite(r.stretch.l2));
        EXPECT_LE(r.stretch.l2, r.l2_history[0]);
        EXPECT_EQ(compute_stretch(disk.mesh, r.uv).l2, r.stretch.l2);
        std::printf(
            "[ param    ] %-10s v_s %4d %-8s %s: boundary %4zu, bulged %2d, L2 %.4f (mean-value %.4f) Linf %.3f flips "
            "%d iterations %d\n",
            file.c_str(), source, crossing ? "crossing" : "gu2002", sname, disk.boundary_loop.size(), r.bulged_chords,
            r.stretch.l2, r.l2_history[0], r.stretch.linf, r.stretch.flipped, r.iterations);
      }
    }
  }
}

TEST(ParamEndToEnd, Rotor) { check_model("rotor.off"); }
TEST(ParamEndToEnd, Eight) { check_model("eight.off"); }
TEST(ParamEndToEnd, Helmet) { check_model("helmet.off"); }
TEST(ParamEndToEnd, Anchor) { check_model("anchor.off"); }
TEST(ParamEndToEnd, Knot) { check_model("knot.off"); }
TEST(ParamEndToEnd, Sphere) { check_model("sphere.off"); }

}  // namespace
}  // namespace hcut
