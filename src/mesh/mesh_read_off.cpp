// OFF reader (also COFF, NOFF, CNOFF, STOFF, ...: extra per-vertex values after x y z are ignored, as
// are face colours after the index list; '#' starts a comment anywhere, also before the header).
// Our own line-based parser rather than OpenMesh's: it must see the declared counts and the line
// where the file stops making sense, to name them in the error.
#include <cerrno>
#include <cstdlib>
#include <string_view>

#include "mesh/errors.h"
#include "mesh/detail/mesh_readers.h"

namespace hcut::detail {
namespace {

struct Line {
  std::string_view text;
  int number;  // 1-based
};

// Splits into lines without comments, dropping blank ones.
std::vector<Line> content_lines(const std::string& content) {
  std::vector<Line> lines;
  size_t pos = 0;
  int number = 0;
  while (pos < content.size()) {
    size_t end = content.find('\n', pos);
    if (end == std::string::npos) end = content.size();
    ++number;
    std::string_view line(content.data() + pos, end - pos);
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    const size_t first = line.find_first_not_of(" \t\r\f\v");
    if (first != std::string_view::npos) {
      const size_t last = line.find_last_not_of(" \t\r\f\v");
      lines.push_back({line.substr(first, last - first + 1), number});
    }
    pos = end + 1;
  }
  return lines;
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  size_t pos = 0;
  while (true) {
    pos = s.find_first_not_of(" \t\r\f\v", pos);
    if (pos == std::string_view::npos) break;
    size_t end = s.find_first_of(" \t\r\f\v", pos);
    if (end == std::string_view::npos) end = s.size();
    out.push_back(s.substr(pos, end - pos));
    pos = end;
  }
  return out;
}

}  // namespace

PolygonSoup read_off(const std::string& path, const std::string& content, LoadReport& report) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  const std::vector<Line> lines = content_lines(content);
  if (lines.empty()) fail("the file is empty (no OFF header)");

  auto at_line = [](const Line& l) { return "line " + std::to_string(l.number); };
  auto number = [&](std::string_view tok, const Line& l, const std::string& what) {
    const std::string s(tok);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0') fail(at_line(l) + ": " + what + ": '" + s + "' is not a number");
    return v;
  };
  auto integer = [&](std::string_view tok, const Line& l, const std::string& what) -> long long {
    const std::string s(tok);
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE)
      fail(at_line(l) + ": " + what + ": '" + s + "' is not an integer");
    return v;
  };

  // Header: [ST][C][N]OFF, optionally followed by the counts on the same line.
  size_t li = 0;
  std::vector<std::string_view> head = tokens(lines[li].text);
  std::string_view keyword = head[0];
  {
    std::string_view k = keyword;
    if (k.size() < 3 || k.substr(k.size() - 3) != "OFF")
      fail(at_line(lines[li]) + ": not an OFF file (expected a header like 'OFF' or 'COFF', found '" +
           std::string(keyword.substr(0, 40)) + "')");
    k.remove_suffix(3);
    if (k.substr(0, 2) == "ST") k.remove_prefix(2);
    if (!k.empty() && k[0] == 'C') k.remove_prefix(1);
    if (!k.empty() && k[0] == 'N') k.remove_prefix(1);
    if (k == "4" || k == "n" || k == "4n")
      fail(at_line(lines[li]) + ": '" + std::string(keyword) + "' (OFF in other than 3 dimensions) is not supported");
    if (!k.empty()) fail(at_line(lines[li]) + ": unknown OFF header '" + std::string(keyword) + "'");
  }
  if (head.size() > 1 && head[1] == "BINARY") fail("binary OFF is not supported");
  std::vector<std::string_view> counts(head.begin() + 1, head.end());
  Line counts_line = lines[li];
  if (counts.empty()) {
    if (++li >= lines.size()) fail("the file ends after the OFF header (truncated: no vertex and face counts)");
    counts = tokens(lines[li].text);
    counts_line = lines[li];
  }
  if (counts.size() < 2) fail(at_line(counts_line) + ": expected the vertex, face (and edge) counts");
  const long long nv = integer(counts[0], counts_line, "vertex count");
  const long long nf = integer(counts[1], counts_line, "face count");
  if (nv < 0 || nf < 0) fail(at_line(counts_line) + ": negative vertex or face count");
  if (nv > 2000000000LL || nf > 2000000000LL) fail(at_line(counts_line) + ": vertex or face count too large");
  report.declared_vertices = static_cast<int>(nv);
  report.declared_faces = static_cast<int>(nf);
  ++li;

  // A line can hold at least two bytes, so counts beyond the file size are truncation.
  auto truncated = [&](const std::string& after) {
    fail("truncated file: the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
         " faces, but the file ends " + after);
  };
  PolygonSoup soup;
  soup.points.reserve(static_cast<size_t>(std::min<long long>(nv, lines.size())));
  for (long long v = 0; v < nv; ++v, ++li) {
    if (li >= lines.size()) truncated("after " + std::to_string(v) + " vertices");
    const auto tok = tokens(lines[li].text);
    const std::string what = "vertex " + std::to_string(v);
    if (tok.size() < 3) fail(at_line(lines[li]) + ": " + what + " has fewer than 3 coordinates");
    soup.points.emplace_back(number(tok[0], lines[li], what), number(tok[1], lines[li], what),
                             number(tok[2], lines[li], what));
  }
  soup.faces.reserve(static_cast<size_t>(std::min<long long>(nf, lines.size())));
  for (long long f = 0; f < nf; ++f, ++li) {
    if (li >= lines.size()) truncated("after " + std::to_string(f) + " faces");
    const auto tok = tokens(lines[li].text);
    const std::string what = "face " + std::to_string(f);
    const long long n = integer(tok[0], lines[li], what + " corner count");
    if (n < 0 || n > static_cast<long long>(tok.size()) - 1)  // not n + 1: n may be LLONG_MAX
      fail(at_line(lines[li]) + ": " + what + " declares " + std::to_string(n) + " corners but lists " +
           std::to_string(tok.size() - 1) + " numbers");
    std::vector<int> face(static_cast<size_t>(n));
    for (long long k = 0; k < n; ++k) {
      const long long idx = integer(tok[k + 1], lines[li], what + " vertex index");
      if (idx < 0 || idx >= nv)
        fail(at_line(lines[li]) + ": " + what + " uses vertex index " + std::to_string(idx) +
             ", out of range (the file has " + std::to_string(nv) + " vertices)");
      face[k] = static_cast<int>(idx);
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

}  // namespace hcut::detail
