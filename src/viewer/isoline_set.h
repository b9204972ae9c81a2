// The exact isolines the viewer draws instead of the fragment shader's (which interpolate the
// vertex distances linearly over each face): the polylines of compute_geodesic_with_isolines
// (geodesic/isolines.h, exact crossings on the edges, chords inside the faces) as line segments.
//
// Which values: `count` isolines spaced range / count apart, at k * range / count for k = 1 ..
// count + 1 (the last one covers a largest distance a little above the range), as the shader
// draws them with the same spacing. The range is the exact field's largest vertex distance, as
// the shader's isolines used it: known only when the exact propagation ends, so while it runs the
// windows near the values of the approximate field shown first are kept, and the crossings solved
// on them at the end (compute_geodesic_with_spaced_isolines; the approximate range is used when the
// two differ by more than the band kept). A new count reruns the exact propagation on the worker
// for the new values (make_isoline_job), while the shader's isolines, same spacing, stand in.
// The UV views draw the same isolines: each segment lies in one input face, so it maps into a cut
// disk's UV through that face's corners (isoline_uv_segments), which also picks the right copy of a
// cut edge or vertex. GL-free.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "geodesic/isoline_crossings.h"
#include "mesh/mesh.h"

namespace hcut::view {

// Opaque, so each of its pixels has exactly this colour (near the shader's isoline colour).
inline constexpr glm::vec3 kExactIsolineColour{0.05f, 0.05f, 0.08f};

struct IsolineDisplay {
  int source = -1;                      // v_s of the field they are on
  int count = 0;                        // the viewer's isoline count they were computed for
  double range = 0;                     // the values are k * range / count
  std::vector<glm::vec3> segments;      // 2 points per chord
  std::vector<int> segment_face;        // per chord: the input face it crosses
  std::vector<glm::vec3> segment_bary;  // 2 per chord: its ends over that face's corners (fv_range order)
  double time_s = 0;                    // the propagation that gathered them
  double spacing() const { return count > 0 ? range / count : 0; }
};

// k * range / count for k = 1 .. count + 1; none when range <= 0 or count <= 0.
std::vector<double> isoline_values(double range, int count);

// The segments of per-value polylines and their chords (as compute_geodesic_with_isolines gives
// them: GeodesicWithIsolines::lines and chords, of the same shape).
std::shared_ptr<const IsolineDisplay> make_isoline_display(
    int source, int count, double range, const std::vector<std::vector<std::vector<Vec3>>>& lines,
    const std::vector<std::vector<std::vector<IsolineChord>>>& chords, double time_s);

// The isolines in a UV map, 2 points per chord: each end through its face's corners' UVs
// (corner_uv: 3 per input face, in fv_range order, as ParamDisplay::corner_uv). Chords of faces
// outside corner_uv are left out.
std::vector<glm::vec2> isoline_uv_segments(const IsolineDisplay& isolines, std::span<const glm::vec2> corner_uv);

}  // namespace hcut::view
