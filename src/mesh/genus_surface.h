// Closed surfaces of a chosen genus, as the iso-surface of an implicit function.
//
// The solid is the smooth union of `genus` solid tori (ring radius 1, tube radius tube_radius) whose
// centre circles lie in the plane z = 0 in a chain along +x, neighbours touching at one point (centre
// of ring k at (2k, 0, 0)); a tube around a chain of g circles is a surface of genus g. Genus 0 is the
// unit sphere. The zero level set is extracted by marching tetrahedra on a regular grid (Freudenthal
// split of each cube into 6 tetrahedra, which always gives a closed manifold), then improved: rounds of
// Delaunay edge flips (only between nearly coplanar faces) and tangential smoothing with projection
// back onto the iso-surface (Newton steps along the gradient).
//
// Deterministic: the same options give the same mesh bit for bit. The seed only shifts the sampling
// grid by a sub-cell offset (seed 0: no shift), which gives another triangulation of the same shape.
#pragma once

#include <cstdint>

#include "mesh/mesh.h"

namespace hcut {

struct GenusSurfaceOptions {
  int genus = 2;               // 0..kMaxGenus
  int resolution = 40;         // grid cells across one ring's outer diameter 2 (1 + tube_radius), >= 6
  double tube_radius = 0.4;    // in (0.1, 0.6]
  double blend = 0.25;         // radius of the smooth union where neighbouring rings meet
  int improvement_rounds = 8;  // rounds of (flips, smoothing); 0 keeps the raw marching-tetrahedra mesh
  uint64_t seed = 0;
  static constexpr int kMaxGenus = 16;
};

struct GenusSurfaceResult {
  Mesh mesh;
  double min_angle_deg = 0;       // smallest triangle angle of the result
  double mean_min_angle_deg = 0;  // mean over triangles of their smallest angle
  int raw_faces = 0;              // faces straight out of marching tetrahedra
  int flips = 0;                  // edge flips made by the improvement
  double max_level_error = 0;     // max |f| over the vertices after projection (f ~ distance units)
};

// Throws std::invalid_argument for options out of range. The result is a closed, connected, oriented
// (outward normals) manifold of the requested genus; a failure of that is an hcut::AlgorithmError.
GenusSurfaceResult make_genus_surface(const GenusSurfaceOptions& options = {});

// Smallest angle (degrees) over the faces of a triangle mesh; 0 for a degenerate triangle.
double min_triangle_angle_deg(const Mesh& mesh, double* mean_min_angle_deg = nullptr);

}  // namespace hcut
