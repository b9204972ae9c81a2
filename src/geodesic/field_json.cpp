// write_field_json: see field_json.h. The text is streamed to the temporary file in chunks, so a
// field of many millions of windows never exists a second time as one string.
#include "geodesic/field_json.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/atomic_file.h"

namespace hcut {
namespace {

// JSON text in a buffer flushed to the file whenever it holds a chunk.
class JsonStream {
 public:
  explicit JsonStream(AtomicFile& file) : file_(file) { buf_.reserve(kChunk + 4096); }
  JsonStream& text(const char* s) {
    buf_ += s;
    return maybe_flush();
  }
  JsonStream& number(double x) {
    if (!std::isfinite(x)) return text("null");  // JSON has no infinity (not in a complete field)
    char s[32];
    const auto r = std::to_chars(s, s + sizeof s, x);
    buf_.append(s, r.ptr);
    return maybe_flush();
  }
  JsonStream& integer(long long x) {
    char s[24];
    const auto r = std::to_chars(s, s + sizeof s, x);
    buf_.append(s, r.ptr);
    return maybe_flush();
  }
  void flush() {
    file_.write(buf_.data(), buf_.size());
    buf_.clear();
  }

 private:
  static constexpr std::size_t kChunk = 1 << 20;
  JsonStream& maybe_flush() {
    if (buf_.size() >= kChunk) flush();
    return *this;
  }
  AtomicFile& file_;
  std::string buf_;
};

}  // namespace

void write_field_json(const std::string& path, const GeodesicField& field) {
  if (!field.windows_kept) throw std::invalid_argument("write_field_json: the field was computed without its windows");
  AtomicFile file(path);
  JsonStream j(file);
  j.text("{\"format\":\"hcut-geodesic-field\",\"version\":1,\"source\":").integer(field.source);
  j.text(",\"vertices\":").integer(static_cast<long long>(field.vertex_distance.size()));
  j.text(",\"complete\":").text(field.complete ? "true" : "false");
  j.text(",\"stop_radius\":").number(field.stop_radius);
  j.text(",\"merge_tolerance\":").number(field.merge_tolerance);
  j.text(
      ",\n\"window\":[\"b0\",\"b1\",\"sx\",\"sy\",\"sigma\",\"face_p\",\"edge_p\",\"source_vertex\",\"pseudo_"
      "source\"]");
  j.text(",\n\"edges\":[");
  for (std::size_t e = 0; e < field.n_edges(); ++e) {
    j.text(e == 0 ? "\n{\"a\":" : ",\n{\"a\":").integer(field.edge_vertex[2 * e]);
    j.text(",\"b\":").integer(field.edge_vertex[2 * e + 1]);
    j.text(",\"length\":").number(field.edge_length[e]);
    j.text(",\"windows\":[");
    for (const Window* w = field.edge_windows_begin(int(e)); w != field.edge_windows_end(int(e)); ++w) {
      j.text(w == field.edge_windows_begin(int(e)) ? "[" : ",[");
      j.number(w->b0).text(",").number(w->b1).text(",").number(w->sx).text(",").number(w->sy).text(",");
      j.number(w->sigma).text(",").integer(w->face_p).text(",").integer(w->edge_p).text(",");
      j.integer(w->source_vertex).text(",").integer(w->pseudo_source).text("]");
    }
    j.text("]}");
  }
  j.text("\n]}\n");
  j.flush();
  file.commit();
}

}  // namespace hcut
