// Loading and saving meshes.
//
// load_mesh reads OFF (also COFF/NOFF/CNOFF, colours, comment lines before the header), OBJ (through
// tinyobjloader), PLY (ASCII and binary) and STL (ASCII and binary, coincident corners welded) through
// OpenMesh's readers into a raw polygon soup, validates the soup itself and builds the Mesh itself
// (OpenMesh's own mesh builder silently drops faces it cannot add; ours refuses the file instead).
// Input vertex order is kept: vertex i of the Mesh is vertex i of the file (for STL, vertices are
// numbered in order of first appearance after welding). Polygon faces are triangulated in the face's
// best-fit plane by ear clipping (concave polygons too, no flipped triangles); the triangles of input
// face k follow those of face k-1, so the Mesh's face order is the file's face order.
//
// Errors: hcut::InputError with a message "<path>: <what is wrong, where>" for an empty, truncated or
// unreadable file, an unknown format, NaN/Inf coordinates or |coordinates| above kMaxCoordinate
// (1e60, polygon_soup.h), face indices out of range, faces repeating a vertex, duplicate faces, non-manifold edges or (bowtie) vertices and non-orientable surfaces.
// Accepted with a warning in LoadReport::warnings: inconsistent orientation (re-oriented), zero-area
// triangles, unreferenced vertices, several components.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace hcut {

struct LoadReport {
  std::string format;                 // "off", "obj", "ply", "stl"
  std::vector<std::string> warnings;  // human-readable, without the "hcut: warning:" prefix
  int declared_vertices = -1;         // from the file's header (-1: the format declares none)
  int declared_faces = -1;
  int input_vertices = 0;         // vertices read
  int input_faces = 0;            // faces (polygons) read
  int polygons_triangulated = 0;  // input faces with more than 3 corners
  int faces_flipped = 0;          // faces re-oriented to agree with their neighbours (0: none)
  int zero_area_faces = 0;        // triangles with (numerically) zero area
  int unreferenced_vertices = 0;  // vertices used by no face
  std::vector<int> face_origin;   // per Mesh face: index of the input face it came from
  // Per Mesh vertex: its input index, when only one component of the input was built
  // (mesh_from_triangles' keep_component_of); empty when vertex i is input vertex i.
  std::vector<int> vertex_origin;
};

// Reads, validates and triangulates a mesh file. Format by extension (.off .obj .ply .stl, any case);
// the content must agree with it. Throws hcut::InputError("<path>: ...") on bad input.
Mesh load_mesh(const std::string& path, LoadReport* report = nullptr);

// Per-corner texture coordinates for save_obj: uv[face_uv[f][k]] is the UV of corner k of face f.
struct ObjUV {
  std::vector<Vec2> uv;
  std::vector<std::array<int, 3>> face_uv;
};

// Writes `v` lines (17 significant digits, so coordinates round-trip exactly), then `vt` lines and
// `f v/vt v/vt v/vt` faces when uv is given, else `f v v v`, in the mesh's face order.
// The file is written to a temporary file in the same folder and renamed: no partial output file.
// Throws hcut::InputError("<path>: ...") when it cannot write, std::invalid_argument on a bad ObjUV.
void save_obj(const std::string& path, const Mesh& mesh, const ObjUV* uv = nullptr);

// Writes an OFF file (17 significant digits), same temporary-file-and-rename rule as save_obj.
void save_off(const std::string& path, const Mesh& mesh);

// Writes `text` to `path` through a temporary file in the same folder and a rename (for other
// outputs of the CLI too). Throws hcut::InputError("<path>: ...") on failure.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace hcut
