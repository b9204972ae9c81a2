// A raw polygon soup (what a file declares) and the validated construction of a Mesh from it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_io.h"

namespace hcut {

struct PolygonSoup {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;  // 0-based vertex indices, any number of corners
};

// Largest accepted |coordinate|: areas take squared norms of products of two differences (~x^4),
// which must stay far from overflow. Real models are many orders of magnitude below it.
inline constexpr double kMaxCoordinate = 1e60;

// Validates the soup and builds the triangle mesh (see mesh_io.h for what is refused and what is
// accepted with a warning). `name` prefixes every error message ("<name>: ..."). Vertex i of the
// result is soup vertex i; faces keep their order (polygons become consecutive triangles).
// Inconsistently oriented components are re-oriented: the first face of each component keeps its
// orientation. Throws hcut::InputError.
Mesh mesh_from_soup(const PolygonSoup& soup, const std::string& name, LoadReport* report = nullptr);

// Point i and the corners of triangle t of an indexed triangle list held elsewhere (the Python
// module's numpy arrays), read in place.
using PointAt = std::function<Vec3(int i)>;
using TriangleAt = std::function<std::array<int64_t, 3>(int t)>;

// The same checks and construction for an indexed triangle list, without a soup in between: the
// mesh is the only copy made. Mesh face t is triangle t; messages say "the mesh has N vertices".
// keep_component_of: a vertex index, or -1. When the triangles form several face-connected
// components (or leave vertices unused) and some triangle uses that vertex, every triangle is still checked, but only that
// vertex's component is built (vertices and faces in input order): report->vertex_origin and
// report->face_origin then give the input index of each mesh vertex and face. Otherwise the whole
// list is built and report->vertex_origin is left empty.
// Throws hcut::InputError("<name>: ...").
Mesh mesh_from_triangles(int n_points, const PointAt& point, int n_triangles, const TriangleAt& triangle,
                         const std::string& name, LoadReport* report = nullptr, int keep_component_of = -1);

}  // namespace hcut
