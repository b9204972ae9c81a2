// The disk a geometry image is resampled on: the cut disk with every chord split at its midpoint.
//
// A chord is an interior edge of the disk whose two ends are both on the boundary loop. On the
// square, a chord whose ends land on one side would squash the faces behind it to zero area, so
// the arc boundary lifts the loop between its ends onto an outward arc (boundary_map.h), and the
// faces behind it map into a circular segment outside the square, often as slivers that a
// regular grid samples badly (a jump between neighbouring samples where the grid is blended onto
// the segment, geometry_image.h). Splitting every chord at its midpoint (each of its two faces
// in two; a face with two or three chords into three or four) leaves the surface as it is, point
// for point, and puts a vertex of the interior on each chord, so that no interior edge joins two
// boundary vertices: then a map onto the square with straight sides has no dividing edge (Floater
// 2003), and the grid is the square itself.
//
// The boundary loop keeps its vertices (same indices, same order); the new vertices come after
// the disk's, each at the midpoint of its chord, with input_vertex -1 (no input vertex of its own).
#pragma once

#include <array>
#include <vector>

#include "cut/disk_mesh.h"
#include "mesh/mesh.h"

namespace hcut {

struct SplitChordsResult {
  DiskMesh disk;                               // the split disk (check: the input disk's)
  std::vector<int> face_origin;                // per face of disk.mesh: the input disk's face it is part of
  std::vector<std::array<int, 2>> chord_ends;  // per new vertex (index = input disk's vertices + k): its chord's ends
  int chords = 0;                              // chords split
};

SplitChordsResult split_chords(const DiskMesh& disk);

// Per-vertex values of the input disk carried to the split disk: the new vertices get the mean of
// their chord's ends.
std::vector<Vec2> split_chords_values(const SplitChordsResult& split, const std::vector<Vec2>& values);

}  // namespace hcut
