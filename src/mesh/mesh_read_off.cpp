// OFF reader (also COFF, NOFF, CNOFF, STOFF, ...: extra per-vertex values after x y z are ignored, as
// are face colours after the index list; '#' starts a comment anywhere, also before the header).
// Our own line-based parser rather than OpenMesh's: it must see the declared counts and the line
// where the file stops making sense, to name them in the error.
//
// One pass over the file's bytes: each content line is found, cut at its comment and trimmed in
// place, and its tokens are parsed where they lie (std::from_chars). A token from_chars does not
// take whole (a leading '+', hexadecimal, out of range, not a number) goes to strtod / strtoll,
// which decide, as they always did, whether it is a number and which.
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "mesh/errors.h"
#include "mesh/detail/mesh_readers.h"

namespace hcut::detail {
namespace {

struct Line {
  std::string_view text;
  int number;  // 1-based
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The file's lines without comments, blank ones skipped, one at a time.
class ContentLines {
 public:
  explicit ContentLines(const std::string& content) : begin_(content.data()), size_(content.size()) {}

  // The next non-blank line; false at the end of the file.
  bool next(Line& line) {
    while (pos_ < size_) {
      const char* start = begin_ + pos_;
      const void* newline = std::memchr(start, '\n', size_ - pos_);
      const size_t length = newline ? static_cast<const char*>(newline) - start : size_ - pos_;
      ++number_;
      pos_ += length + 1;
      const void* hash = std::memchr(start, '#', length);
      const char* end = hash ? static_cast<const char*>(hash) : start + length;
      while (start < end && is_space(*start)) ++start;
      while (end > start && is_space(end[-1])) --end;
      if (start < end) {
        line = {std::string_view(start, static_cast<size_t>(end - start)), number_};
        return true;
      }
    }
    return false;
  }

 private:
  const char* begin_;
  size_t size_;
  size_t pos_ = 0;
  int number_ = 0;
};

// The token of `s` starting at or after `pos` (empty: none left); pos moves past it.
std::string_view next_token(std::string_view s, size_t& pos) {
  while (pos < s.size() && is_space(s[pos])) ++pos;
  const size_t first = pos;
  while (pos < s.size() && !is_space(s[pos])) ++pos;
  return s.substr(first, pos - first);
}

size_t count_tokens(std::string_view s) {
  size_t n = 0, pos = 0;
  while (!next_token(s, pos).empty()) ++n;
  return n;
}

}  // namespace

PolygonSoup read_off(const std::string& path, const std::string& content, LoadReport& report) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  ContentLines lines(content);
  Line line;
  if (!lines.next(line)) fail("the file is empty (no OFF header)");

  auto at_line = [](const Line& l) { return "line " + std::to_string(l.number); };
  auto number = [&](std::string_view tok, const Line& l, auto&& what) {
    double v = 0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec == std::errc() && end == tok.data() + tok.size()) return v;
    const std::string s(tok);
    char* strtod_end = nullptr;
    v = std::strtod(s.c_str(), &strtod_end);
    if (s.empty() || *strtod_end != '\0') fail(at_line(l) + ": " + what() + ": '" + s + "' is not a number");
    return v;
  };
  auto integer = [&](std::string_view tok, const Line& l, auto&& what) -> long long {
    long long v = 0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec == std::errc() && end == tok.data() + tok.size()) return v;
    const std::string s(tok);
    errno = 0;
    char* strtoll_end = nullptr;
    v = std::strtoll(s.c_str(), &strtoll_end, 10);
    if (s.empty() || *strtoll_end != '\0' || errno == ERANGE)
      fail(at_line(l) + ": " + what() + ": '" + s + "' is not an integer");
    return v;
  };

  // Header: [ST][C][N]OFF, optionally followed by the counts on the same line.
  size_t pos = 0;
  const std::string_view keyword = next_token(line.text, pos);
  {
    std::string_view k = keyword;
    if (k.size() < 3 || k.substr(k.size() - 3) != "OFF")
      fail(at_line(line) + ": not an OFF file (expected a header like 'OFF' or 'COFF', found '" +
           std::string(keyword.substr(0, 40)) + "')");
    k.remove_suffix(3);
    if (k.substr(0, 2) == "ST") k.remove_prefix(2);
    if (!k.empty() && k[0] == 'C') k.remove_prefix(1);
    if (!k.empty() && k[0] == 'N') k.remove_prefix(1);
    if (k == "4" || k == "n" || k == "4n")
      fail(at_line(line) + ": '" + std::string(keyword) + "' (OFF in other than 3 dimensions) is not supported");
    if (!k.empty()) fail(at_line(line) + ": unknown OFF header '" + std::string(keyword) + "'");
  }
  std::string_view count_tok[2];
  count_tok[0] = next_token(line.text, pos);
  if (count_tok[0] == "BINARY") fail("binary OFF is not supported");
  if (count_tok[0].empty()) {
    if (!lines.next(line)) fail("the file ends after the OFF header (truncated: no vertex and face counts)");
    pos = 0;
    count_tok[0] = next_token(line.text, pos);
  }
  const Line counts_line = line;
  count_tok[1] = next_token(line.text, pos);
  if (count_tok[1].empty()) fail(at_line(counts_line) + ": expected the vertex, face (and edge) counts");
  const long long nv = integer(count_tok[0], counts_line, [] { return std::string("vertex count"); });
  const long long nf = integer(count_tok[1], counts_line, [] { return std::string("face count"); });
  if (nv < 0 || nf < 0) fail(at_line(counts_line) + ": negative vertex or face count");
  if (nv > 2000000000LL || nf > 2000000000LL) fail(at_line(counts_line) + ": vertex or face count too large");
  report.declared_vertices = static_cast<int>(nv);
  report.declared_faces = static_cast<int>(nf);

  auto truncated = [&](const std::string& after) {
    fail("truncated file: the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
         " faces, but the file ends " + after);
  };
  // A content line takes at least two bytes, so no more than size / 2 records fit in the file.
  const long long max_lines = static_cast<long long>(content.size() / 2 + 1);
  PolygonSoup soup;
  soup.points.reserve(static_cast<size_t>(std::min(nv, max_lines)));
  for (long long v = 0; v < nv; ++v) {
    if (!lines.next(line)) truncated("after " + std::to_string(v) + " vertices");
    const auto what = [v] { return "vertex " + std::to_string(v); };
    pos = 0;
    std::string_view tok[3];
    for (auto& t : tok) t = next_token(line.text, pos);
    if (tok[2].empty()) fail(at_line(line) + ": " + what() + " has fewer than 3 coordinates");
    soup.points.emplace_back(number(tok[0], line, what), number(tok[1], line, what), number(tok[2], line, what));
  }
  soup.faces.reserve(static_cast<size_t>(std::min(nf, max_lines)));
  std::vector<std::string_view> tok;
  for (long long f = 0; f < nf; ++f) {
    if (!lines.next(line)) truncated("after " + std::to_string(f) + " faces");
    const auto what = [f] { return "face " + std::to_string(f); };
    pos = 0;
    const long long n =
        integer(next_token(line.text, pos), line, [&] { return what() + " corner count"; });
    // The corner count is checked against the numbers on the line before any index is read.
    tok.clear();
    while (n >= 0 && static_cast<long long>(tok.size()) < n) {
      const std::string_view t = next_token(line.text, pos);
      if (t.empty()) break;
      tok.push_back(t);
    }
    if (n < 0 || n > static_cast<long long>(tok.size()))
      fail(at_line(line) + ": " + what() + " declares " + std::to_string(n) + " corners but lists " +
           std::to_string(count_tokens(line.text) - 1) + " numbers");
    std::vector<int> face(static_cast<size_t>(n));
    for (long long k = 0; k < n; ++k) {
      const long long idx = integer(tok[k], line, [&] { return what() + " vertex index"; });
      if (idx < 0 || idx >= nv)
        fail(at_line(line) + ": " + what() + " uses vertex index " + std::to_string(idx) +
             ", out of range (the file has " + std::to_string(nv) + " vertices)");
      face[k] = static_cast<int>(idx);
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

}  // namespace hcut::detail
