// reread_ply_coordinates: see ply_coordinates.h.
#include "mesh/detail/ply_coordinates.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "mesh/errors.h"

namespace hcut::detail {
namespace {

int scalar_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// One binary scalar as a double, in the file's byte order.
double read_scalar(const unsigned char* p, const std::string& t, bool big_endian) {
  unsigned char b[8];
  const int n = scalar_size(t);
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
  // Integer coordinates (allowed by PLY): exact in a double.
  uint64_t u = 0;
  for (int i = n - 1; i >= 0; --i) u = (u << 8) | b[i];
  const bool is_signed = t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
  if (is_signed && n < 8 && (u >> (8 * n - 1)))
    return static_cast<double>(static_cast<int64_t>(u) - (int64_t(1) << (8 * n)));
  return static_cast<double>(u);
}

}  // namespace

bool reread_ply_coordinates(const std::string& path, const std::string& content, std::size_t body,
                            const std::string& format, const std::vector<PlyElement>& elements,
                            std::vector<Vec3>& points) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  std::size_t vertex = elements.size();
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == "vertex") {
      vertex = i;
      break;
    }
  if (vertex == elements.size()) return false;
  const PlyElement& ve = elements[vertex];
  int axis_property[3] = {-1, -1, -1};
  for (int k = 0; k < static_cast<int>(ve.properties.size()); ++k) {
    const PlyProperty& p = ve.properties[k];
    if (p.list) return false;
    if (p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z' && axis_property[p.name[0] - 'x'] < 0)
      axis_property[p.name[0] - 'x'] = k;
  }
  for (const int k : axis_property)
    if (k < 0) return false;
  if (static_cast<long long>(points.size()) != ve.count) return false;

  if (format == "ascii") {
    // One element per line, in header order (as the caller's check of the body assumes).
    std::size_t pos = body;
    auto next_line = [&](std::size_t& b, std::size_t& e) {
      if (pos >= content.size()) fail("truncated PLY: fewer lines than the header declares");
      b = pos;
      e = content.find('\n', pos);
      if (e == std::string::npos) e = content.size();
      pos = e + 1;
    };
    std::size_t b = 0, e = 0;
    for (std::size_t i = 0; i < vertex; ++i)
      for (long long j = 0; j < elements[i].count; ++j) next_line(b, e);
    std::string line;
    for (long long v = 0; v < ve.count; ++v) {
      next_line(b, e);
      line.assign(content, b, e - b);
      const char* s = line.c_str();
      double value[3] = {0, 0, 0};
      for (int k = 0; k < static_cast<int>(ve.properties.size()); ++k) {
        char* stop = nullptr;
        const double x = std::strtod(s, &stop);
        if (stop == s) fail("malformed PLY: vertex " + std::to_string(v) + " has too few numbers");
        s = stop;
        for (int a = 0; a < 3; ++a)
          if (axis_property[a] == k) value[a] = x;
      }
      points[v] = Vec3(value[0], value[1], value[2]);
    }
    return true;
  }

  const bool big = format == "binary_big_endian";
  std::size_t offset = body;
  for (std::size_t i = 0; i < vertex; ++i) {
    std::size_t row = 0;
    for (const PlyProperty& p : elements[i].properties) {
      if (p.list) return false;
      row += scalar_size(p.type);
    }
    offset += row * static_cast<std::size_t>(elements[i].count);
  }
  std::size_t row = 0, axis_offset[3] = {0, 0, 0};
  for (int k = 0; k < static_cast<int>(ve.properties.size()); ++k) {
    for (int a = 0; a < 3; ++a)
      if (axis_property[a] == k) axis_offset[a] = row;
    row += scalar_size(ve.properties[k].type);
  }
  if (offset > content.size() || (content.size() - offset) / row < static_cast<std::size_t>(ve.count))
    fail("truncated binary PLY: the header declares " + std::to_string(ve.count) + " vertices of " +
         std::to_string(row) + " bytes");
  const auto* data = reinterpret_cast<const unsigned char*>(content.data()) + offset;
  for (long long v = 0; v < ve.count; ++v) {
    const unsigned char* r = data + static_cast<std::size_t>(v) * row;
    double value[3];
    for (int a = 0; a < 3; ++a) value[a] = read_scalar(r + axis_offset[a], ve.properties[axis_property[a]].type, big);
    points[v] = Vec3(value[0], value[1], value[2]);
  }
  return true;
}

}  // namespace hcut::detail
