// The exact engine's numerical tolerances, shared by its pieces (see exact_geodesic.h for what they
// mean to a caller).
#pragma once

#include <limits>
#include <numbers>

namespace hcut::geodesic_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Windows narrower than kSliver * L are dropped; gaps up to kGapClose * L left by dropped slivers are
// closed in the output (the distance is 1-Lipschitz, so this moves distances by at most that much).
constexpr double kSliver = 1e-13;
constexpr double kGapClose = 1e-8;
// Ray hits within kSnap (relative) of an edge's endpoint are moved onto it, so a vertex met exactly
// by a wedge's boundary ray gets its distance despite round-off.
constexpr double kSnap = 1e-10;
// A new window replaces an old one only where it is shorter by more than this (relative): equal
// windows reached along two unfoldings keep the first one, deterministically.
constexpr double kBetterTol = 1e-12;
// The pruning filter's strict margin (relative), so that round-off cannot make it fire on a tie.
constexpr double kPruneMargin = 1e-11;
// Vertices with a total angle above 2π(1 - kFlatTol) are pseudo-sources (flat ones included:
// straight paths through them would otherwise only be covered in the limit).
constexpr double kFlatTol = 1e-9;
// Corners whose height is below kDegenerate times the edge length count as degenerate.
constexpr double kDegenerate = 1e-12;
// Faces with an edge or a height below kThinFace times their longest edge are too thin for the
// wavefront engine's rules (wavefront_distances.h): its tolerances (kSnap, kPruneMargin, relative
// to whole edges and distances) are then as large as the face's own features, and a window carried
// across such a face can lose its shortest paths or gain shorter ones.
constexpr double kThinFace = 1e-8;
// Interior vertices whose total angle is below kSharpCone (radians; a far outlier's spike) are too
// sharp for the wavefront engine: its windows, compared only with those of the same list, can wind
// around such a cone tip about pi / angle times, each turn costing a round of carries and its
// round-off.
constexpr double kSharpCone = 1e-3;
// Width of the queue's buckets (bucket_queue.h), in median edge lengths: windows whose smallest
// distances differ by less than this may be propagated in either order. The median, not the mean:
// a few far outliers (a stray vertex, a spike) would make the mean, and so the buckets, as wide as the
// whole rest of the mesh, whose windows would then all come out of one bucket in last-in-first-out
// order, which costs far more propagation work than distance order.
constexpr double kBucketWidth = 0.1;
// An edge is final (keep_field = false) when every distance on it is below the queue's lower bound
// by more than this (relative): keys never fall below that bound by more than round-off, so no
// later window can displace anything on the edge (kBetterTol is far smaller).
constexpr double kFinalMargin = 1e-9;
// The largest bounding-box diagonal, in median edge lengths, across which the engine promises every
// vertex a distance: the tolerances above are relative to the distances, so across a wider spread (a
// stray vertex far from the rest) they can exceed whole edges of the rest, and windows there be lost.
// A vertex left without a distance on such a mesh is the input's error, on any other a bug.
constexpr double kMaxSpread = 1e7;

}  // namespace hcut::geodesic_detail
