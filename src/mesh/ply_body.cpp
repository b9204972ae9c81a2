// read_ply_body: see detail/ply_format.h.
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "mesh/detail/ply_format.h"
#include "mesh/errors.h"

namespace hcut::detail {
namespace {

bool is_float_type(const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; }

// What the body's values go to: per property of an element, the vertex axis (0..2) it fills, or
// that it is the face's index list, or nothing.
struct PropertyRole {
  int axis = -1;
  bool face_indices = false;
};

std::vector<std::vector<PropertyRole>> property_roles(const PlyHeader& h) {
  std::vector<std::vector<PropertyRole>> roles;
  for (const PlyElement& el : h.elements) {
    std::vector<PropertyRole> r(el.properties.size());
    for (std::size_t k = 0; k < el.properties.size(); ++k) {
      const PlyProperty& p = el.properties[k];
      if (el.name == "vertex" && !p.list() && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z')
        r[k].axis = p.name[0] - 'x';
      if (el.name == "face" && p.list() && (p.name == "vertex_indices" || p.name == "vertex_index"))
        r[k].face_indices = true;
    }
    roles.push_back(std::move(r));
  }
  return roles;
}

// A face's vertex index, which must fit an int (the soup's validation then checks its range).
int to_index(const std::string& path, double v, long long face) {
  if (v < INT_MIN || v > INT_MAX)
    throw InputError(path + ": PLY face " + std::to_string(face) + " has the vertex index " +
                     std::to_string(static_cast<long long>(v)) + ", out of range");
  return static_cast<int>(v);
}

// "the header declares 5 vertices and 6 faces", for truncation messages.
std::string declared(const PlyHeader& h) {
  return "the header declares " + std::to_string(h.vertices) + " vertices and " + std::to_string(h.faces) + " faces";
}

// Upper bound for reserving: a count the file cannot hold is refused while reading, not allocated.
std::size_t reservable(long long count, std::size_t bytes_left, std::size_t min_bytes_per_item) {
  return static_cast<std::size_t>(std::min<long long>(count, static_cast<long long>(bytes_left / min_bytes_per_item)));
}

void read_ascii(const std::string& path, const std::string& content, const PlyHeader& h, PolygonSoup& soup) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  const auto roles = property_roles(h);
  std::size_t pos = h.body;
  std::vector<std::string> toks;
  std::string line;
  for (std::size_t e = 0; e < h.elements.size(); ++e) {
    const PlyElement& el = h.elements[e];
    if (el.name == "vertex") soup.points.reserve(reservable(el.count, content.size() - pos, 6));
    if (el.name == "face") soup.faces.reserve(reservable(el.count, content.size() - pos, 8));
    for (long long i = 0; i < el.count; ++i) {
      if (pos >= content.size())
        fail("truncated PLY: " + declared(h) + ", but the file ends before " + el.name + " " + std::to_string(i));
      std::size_t eol = content.find('\n', pos);
      if (eol == std::string::npos) eol = content.size();
      line.assign(content, pos, eol - pos);
      pos = eol + 1;
      // The line must hold exactly what the header declares, each number whole and in its type's range.
      toks.clear();
      for (std::size_t a = line.find_first_not_of(" \t\r"); a != std::string::npos;) {
        const std::size_t b = line.find_first_of(" \t\r", a);
        toks.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
        a = b == std::string::npos ? b : line.find_first_not_of(" \t\r", b);
      }
      auto what = [&] { return el.name + " " + std::to_string(i); };  // only for messages
      std::size_t k = 0;
      auto number = [&](const std::string& type, const char* label = nullptr) -> double {
        if (k >= toks.size())
          fail("malformed PLY: " + what() + " has " + std::to_string(toks.size()) +
               " numbers on its line, fewer than the header declares");
        const std::string& tok = toks[k++];
        auto bad = [&] { return "malformed PLY: " + what() + " has '" + tok.substr(0, 20) + "', which is not "; };
        if (tok.find_first_not_of("0123456789+-.eE") != std::string::npos) fail(bad() + "a number");
        char* stop = nullptr;
        errno = 0;
        if (is_float_type(type)) {
          const double v = std::strtod(tok.c_str(), &stop);
          if (stop != tok.c_str() + tok.size() || !std::isfinite(v) || (errno == ERANGE && v != 0))
            fail(bad() + "a finite " + type);
          return v;
        }
        const long long v = std::strtoll(tok.c_str(), &stop, 10);
        long long lo = 0, hi = 0;
        if (type == "char" || type == "int8")
          lo = -128, hi = 127;
        else if (type == "uchar" || type == "uint8")
          lo = 0, hi = 255;
        else if (type == "short" || type == "int16")
          lo = -32768, hi = 32767;
        else if (type == "ushort" || type == "uint16")
          lo = 0, hi = 65535;
        else if (type == "int" || type == "int32")
          lo = -2147483648LL, hi = 2147483647LL;
        else
          lo = 0, hi = 4294967295LL;  // uint, uint32
        if (stop != tok.c_str() + tok.size() || errno == ERANGE || v < lo || v > hi)
          fail(bad() + (label ? label : ("a " + type).c_str()));
        return static_cast<double>(v);
      };
      double xyz[3] = {0, 0, 0};
      for (std::size_t p = 0; p < el.properties.size(); ++p) {
        const PlyProperty& prop = el.properties[p];
        if (!prop.list()) {
          const double v = number(prop.type);
          if (roles[e][p].axis >= 0) xyz[roles[e][p].axis] = v;
          continue;
        }
        const double n = number(prop.count_type, "a valid list count");
        if (n < 0 || n > static_cast<double>(toks.size() - k))
          fail("malformed PLY: " + what() + " has the list count '" + toks[k - 1].substr(0, 20) + "' followed by " +
               std::to_string(toks.size() - k) + " numbers");
        std::vector<int> face;
        for (int j = 0; j < static_cast<int>(n); ++j) {
          const double v = number(prop.type);
          if (roles[e][p].face_indices) face.push_back(to_index(path, v, i));
        }
        if (roles[e][p].face_indices) soup.faces.push_back(std::move(face));
      }
      if (k != toks.size())
        fail("malformed PLY: " + what() + " has " + std::to_string(toks.size()) +
             " numbers on its line, the header declares " + std::to_string(k));
      if (el.name == "vertex") soup.points.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  }
}

// One binary scalar as a double, in the file's byte order. Integers are exact in a double.
double binary_scalar(const unsigned char* p, const std::string& t, bool big_endian) {
  unsigned char b[8];
  const int n = ply_scalar_size(t);
  for (int i = 0; i < n; ++i) b[i] = big_endian ? p[n - 1 - i] : p[i];  // to little endian
  if (t == "double" || t == "float64") {
    double v;
    std::memcpy(&v, b, 8);
    return v;
  }
  if (t == "float" || t == "float32") {
    float v;
    std::memcpy(&v, b, 4);
    return v;
  }
  uint64_t u = 0;
  for (int i = n - 1; i >= 0; --i) u = (u << 8) | b[i];
  const bool is_signed = t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
  if (is_signed && (u >> (8 * n - 1))) return static_cast<double>(static_cast<int64_t>(u) - (int64_t(1) << (8 * n)));
  return static_cast<double>(u);
}

void read_binary(const std::string& path, const std::string& content, const PlyHeader& h, PolygonSoup& soup) {
  const bool big = h.format == "binary_big_endian";
  const auto roles = property_roles(h);
  const auto* data = reinterpret_cast<const unsigned char*>(content.data());
  std::size_t pos = h.body;
  for (std::size_t e = 0; e < h.elements.size(); ++e) {
    const PlyElement& el = h.elements[e];
    if (el.properties.empty()) continue;  // nothing stored
    std::size_t min_row = 0;  // bytes of one element with empty lists
    for (const PlyProperty& p : el.properties) min_row += ply_scalar_size(p.list() ? p.count_type : p.type);
    auto truncated = [&](long long i) {
      return InputError(path + ": truncated binary PLY: " + declared(h) + ", but the file ends inside " + el.name +
                        " " + std::to_string(i));
    };
    if (static_cast<unsigned long long>(el.count) > (content.size() - pos) / min_row)
      throw InputError(path + ": truncated binary PLY: " + declared(h) + ", but the " +
                       std::to_string(content.size() - pos) + " bytes left cannot hold " + std::to_string(el.count) +
                       " " + el.name + " elements of at least " + std::to_string(min_row) + " bytes");
    if (el.name == "vertex") soup.points.reserve(static_cast<std::size_t>(el.count));
    if (el.name == "face") soup.faces.reserve(static_cast<std::size_t>(el.count));
    auto take = [&](const std::string& type, long long i) {
      const std::size_t n = static_cast<std::size_t>(ply_scalar_size(type));
      if (content.size() - pos < n) throw truncated(i);
      const double v = binary_scalar(data + pos, type, big);
      pos += n;
      return v;
    };
    for (long long i = 0; i < el.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for (std::size_t p = 0; p < el.properties.size(); ++p) {
        const PlyProperty& prop = el.properties[p];
        if (!prop.list()) {
          const double v = take(prop.type, i);
          if (roles[e][p].axis >= 0) xyz[roles[e][p].axis] = v;
          continue;
        }
        const double n = take(prop.count_type, i);
        const std::size_t item = static_cast<std::size_t>(ply_scalar_size(prop.type));
        if (n < 0) throw InputError(path + ": malformed binary PLY: " + el.name + " " + std::to_string(i) +
                                    " has a negative list count");
        if (n > static_cast<double>((content.size() - pos) / item))
          throw InputError(path + ": truncated binary PLY: " + declared(h) + ", but " + el.name + " " +
                           std::to_string(i) + "'s list of " + std::to_string(static_cast<long long>(n)) +
                           " items runs past the end of the file");
        if (!roles[e][p].face_indices) {
          pos += static_cast<std::size_t>(n) * item;
          continue;
        }
        std::vector<int> face(static_cast<std::size_t>(n));
        for (int& v : face) v = to_index(path, take(prop.type, i), i);
        soup.faces.push_back(std::move(face));
      }
      if (el.name == "vertex") soup.points.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  }
}

}  // namespace

PolygonSoup read_ply_body(const std::string& path, const std::string& content, const PlyHeader& header) {
  PolygonSoup soup;
  if (header.format == "ascii")
    read_ascii(path, content, header, soup);
  else
    read_binary(path, content, header, soup);
  return soup;
}

}  // namespace hcut::detail
