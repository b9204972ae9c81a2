// What the viewer draws, prepared on the worker thread from the engine's products (the input Mesh,
// a GeodesicField, a pipeline result): per-corner vertex arrays and line segments in the input
// mesh's numbering and positions, ready to upload. Building these is bookkeeping, not geometry: every
// value comes from the Mesh or the PipelineResult. Immutable once built; shared with the GL thread by
// shared_ptr<const ...>.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"
#include "mesh/mesh_io.h"
#include "param/param_result.h"
#include "pipeline/pipeline.h"
#include "pipeline/source_search.h"
#include "viewer/bvh.h"
#include "viewer/isoline_set.h"

namespace hcut::view {

// The loaded input model: what stays while v_s changes.
struct ModelData {
  std::string path;
  Mesh mesh;                                  // the input mesh as loaded (input numbering)
  MeshConnectivity connectivity;              // of `mesh`, built once for every geodesic from it
  std::vector<std::string> warnings;          // the loader's warnings
  std::vector<std::array<int, 3>> triangles;  // per face, its corners (the order of all corner arrays)
  std::vector<glm::vec3> corner_position;     // 3 per face
  std::vector<glm::vec3> corner_normal;       // 3 per face: area-weighted vertex normals (shading)
  std::vector<glm::vec3> vertex_position;     // per vertex (indexed drawing when no per-corner data)
  std::vector<glm::vec3> vertex_normal;
  std::vector<uint32_t> triangle_indices;  // 3 per face
  TriangleBVH bvh;                         // for picking
  glm::dvec3 lo{0.0}, hi{0.0};             // bounding box
  bool outward = true;                     // faces wind outward (enclosed signed volume >= 0): culling culls GL_BACK
  int n_vertices = 0, n_edges = 0, n_faces = 0;
  int genus = 0, components = 0, boundary_loops = 0;  // of the whole input (compute_topology), known on load
};

struct FieldDisplay {
  int source = -1;                     // v_s, input numbering
  std::vector<float> corner_distance;  // 3 per face; -1 where the field does not reach
  std::vector<float> vertex_distance;  // per vertex; -1 where the field does not reach
  double max_distance = 0;
  std::size_t windows = 0;
  double time_s = 0;
  bool complete = false;
  bool approximate = false;  // Surazhsky et al.'s approximate algorithm: shown as "approximate" wherever it is used
};

struct ParamDisplay {
  BoundaryShape shape = BoundaryShape::Square;
  std::vector<glm::vec2> corner_uv;             // 3 per input face (0,0 outside v_s's component)
  std::vector<float> corner_stretch;            // 3 per input face: the face's normalized L2(T); -1 none
  std::vector<glm::vec2> boundary_segments;     // the disk's boundary loop in UV, 2 per segment
  std::vector<glm::vec3> boundary_segments_3d;  // the same loop on the surface
  std::vector<int> boundary_segment;            // per boundary segment: the cut segment it is a copy of (-1 none)
  std::vector<std::array<int, 2>> boundary_input_edge;  // per boundary segment: the input edge it copies
  glm::vec2 uv_lo{0.0f}, uv_hi{1.0f};
  double l2 = 0, linf = 0;
  int flipped = 0, iterations = 0;
  float stretch_max_shown = 2.0f;  // colour scale top of the stretch map
};

struct MethodDisplay {
  CutMethod method = CutMethod::Crossing;
  std::vector<glm::vec3> cut_segments;  // 2 per cut edge
  std::vector<int> cut_segment;         // per cut edge: its segment of the cut graph (cut_segments.h)
  int segment_count = 0;
  int cut_edges = 0;
  double length = 0, length_before = 0;
  double time_s = 0;  // the method's total time (cut, shorten, param)
  StepTimes times;
  DiskCheck disk;
  std::optional<ParamDisplay> square, circle;
  const ParamDisplay* param(bool circle_shape) const {
    const auto& p = circle_shape ? circle : square;
    return p ? &*p : nullptr;
  }
};

enum EdgeClass { kGreen = 0, kBlue = 1, kRed = 2, kYellow = 3, kEdgeClassCount = 4 };

struct ClassesDisplay {
  std::array<std::vector<glm::vec3>, kEdgeClassCount> segments;  // 2 per edge, per class
  std::array<int, kEdgeClassCount> count{};
  int h1_red = -1, h1_rho = -1;
};

// The "suggest v_s" search (search_source): the candidate table and where the candidates lie.
struct SourceSearchDisplay {
  SourceSearchResult result;
  std::vector<glm::vec3> candidate_position;  // per candidate, its vertex's position
  double time_s = 0;
};

// The geometry images (geometry_image.h) of the two slots' methods: the square map resampled on an
// N x N grid, positions normalized to the samples' bounding box as 8-bit RGB for display.
struct GeometryImageDisplay {
  int size = 0;  // N
  std::array<CutMethod, 2> methods{CutMethod::Gu2002, CutMethod::Crossing};
  std::array<std::vector<uint8_t>, 2> rgb;  // per slot: N * N * 3, row j = v = j / (N - 1); empty: no square map
  std::array<double, 2> time_s{0.0, 0.0};
  // Per slot, what was resampled (geometry_image_search.h, as `hcut gim`): the kept cut, whether
  // its boundary was mated, its remesh's Hausdorff distance / diagonal, and the cuts weighed.
  std::array<std::string, 2> cut;
  std::array<bool, 2> mated{false, false};
  std::array<double, 2> fraction{0.0, 0.0};
  std::array<int, 2> candidates{0, 0};
};

// Everything one job produced; parts are null until computed.
struct SceneData {
  std::shared_ptr<const ModelData> model;
  std::shared_ptr<const FieldDisplay> field;
  std::shared_ptr<const IsolineDisplay> isolines;  // exact isolines of the exact field (isoline_set.h)
  std::shared_ptr<const ClassesDisplay> classes;
  std::shared_ptr<const MethodDisplay> gu2002, crossing, tree_cotree, greedy_basis;
  std::shared_ptr<const PipelineResult> result;                // kept for export
  std::shared_ptr<const SourceSearchDisplay> source_search;    // the last suggest-v_s table, kept on a new v_s
  std::shared_ptr<const GeometryImageDisplay> geometry_image;  // of this scene's maps (dropped on a new v_s)
  int genus = 0, boundary_loops = 0;
  double pipeline_time_s = 0;
  const MethodDisplay* method(CutMethod m) const {
    return (m == CutMethod::Gu2002       ? gu2002
            : m == CutMethod::Crossing   ? crossing
            : m == CutMethod::TreeCotree ? tree_cotree
                                         : greedy_basis)
        .get();
  }
};

// Builders (worker thread). Each throws hcut::AlgorithmError if the data do not fit the model.
std::shared_ptr<const ModelData> make_model_data(std::string path, Mesh mesh, std::vector<std::string> warnings);
// Field on the input mesh itself (input numbering).
std::shared_ptr<const FieldDisplay> make_field_display(const ModelData& model, const GeodesicField& field,
                                                       double time_s);
// Field, classes and methods of a pipeline result (its mesh is v_s's component of the input).
void fill_from_result(const ModelData& model, std::shared_ptr<const PipelineResult> result, SceneData& scene);

}  // namespace hcut::view
