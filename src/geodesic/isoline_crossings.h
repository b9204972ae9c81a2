// Where isolines of a geodesic field cross the edges, solved exactly on the windows, and the
// polylines they make: the one definition that geodesic_isolines (from a whole field) and
// compute_geodesic_with_isolines (while propagating, without the field) share (isolines.h).
//
// On a window (sigma, sx, sy, [b0, b1)) the value c is reached where sigma + |x - s| = c:
// x = sx -+ sqrt((c - sigma)^2 - sy^2), kept when it lies in [b0, b1) (one owner per point, as the
// windows partition the edge). The distance rises through x along the edge's x axis when x > sx,
// against it when x < sx (the window's own slope there). Inside a face the curve between two
// crossings is replaced by its chord; a face with four crossings (a saddle of the distance inside
// the face) pairs them consecutively along its boundary, starting at one where the distance rises
// along the boundary's direction. Chords are chained into polylines, open ones from their ends
// first, then closed ones, which repeat their first point at the end.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "geodesic/geodesic_field.h"
#include "mesh/mesh.h"

namespace hcut {

// One segment of an isoline: the face it crosses and its two ends (on two of the face's edges, or
// at a corner) in barycentric coordinates over the face's corners, in face_corners order
// (surface_point.h: mesh.fv_range(face)).
struct IsolineChord {
  int face = -1;
  std::array<std::array<double, 3>, 2> bary{};
};

// The polylines of one value and, per polyline, its segments' chords: chords[i][j] is the segment
// from lines[i][j] to lines[i][j + 1] (empty when not asked for).
struct IsolinePolylines {
  std::vector<std::vector<Vec3>> lines;
  std::vector<std::vector<IsolineChord>> chords;
};

// The crossings of a list of values on the edges of one mesh, gathered edge by edge (in any order,
// an edge's windows in one or several calls), then assembled into polylines per value.
class IsolineCrossings {
 public:
  // values: the isovalues (any order; duplicates give the same polylines twice).
  IsolineCrossings(std::vector<double> values, int n_edges);

  // Adds the crossings of every value on edge e from some of its windows (those of the field, or
  // a part of them: windows given in separate calls must not overlap).
  void add(int e, std::span<const Window> windows);

  const std::vector<double>& values() const { return values_; }
  std::size_t size() const { return crossings_.size(); }  // crossings of all values

  // The polylines of values()[k] on `mesh` (the mesh the windows are on), with the edge frames of
  // `field` (edge_length and edge_vertex: its windows are not read). Precondition: 0 <= k < values
  // (std::out_of_range), n_edges matches (std::invalid_argument).
  std::vector<std::vector<Vec3>> polylines(const Mesh& mesh, const GeodesicField& field, std::size_t k) const;
  // The same polylines, with their chords when with_chords.
  IsolinePolylines paths(const Mesh& mesh, const GeodesicField& field, std::size_t k, bool with_chords) const;

 private:
  struct Crossing {
    uint32_t value;  // index into values_
    int edge;
    double x;     // along the edge's frame
    int8_t rise;  // +1: the distance rises along +x through x; -1: along -x; 0: neither (tangent)
  };
  std::vector<double> values_;
  std::vector<uint32_t> order_;  // indices of values_ sorted by value
  int n_edges_;
  std::vector<Crossing> crossings_;
};

}  // namespace hcut
