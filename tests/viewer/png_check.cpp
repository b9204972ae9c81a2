// Checks a screenshot written by hcut-view's headless mode (used by the xvfb tests):
//   png_check FILE WxH field|compare|compare-trees|uv
// field:   size, not blank, the geodesic colour map present (low, middle and high distances).
// compare: both halves contain cut lines in the legend's colours (left yellow = original,
//          right red = paths crossing), counted inside the 3D views (not the legend boxes).
// uv:      the square parameterization fills its square (inside the disk boundary's box).
// views:   rectangles of views (x,y,w,h,3d|uv): each holds a model wholly inside it, a 3D one at Fit's size.
// classes: blue and red edge-class lines are drawn, and nowhere blended into a purple that no legend
//          has (where the sets overlap each keeps its colour).
// candidates: the suggest-v_s candidates are marked: at least two separate discs of their colour.
// gim: the geometry-image picture: each half shows one filled square image (side >= 80% of what the
//      half leaves below the window's controls) without background pixels inside it.
// isolines: the exact isolines are drawn: enough pixels of exactly their colour (kExactIsolineColour,
//      which the shader's isolines, mixed into the lit surface, do not produce), spread over the model.
// isolines-pair: the same in each half of the picture (two views side by side: both UV maps).
// Exit 0 when the picture passes, 1 with a message otherwise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wsign-compare"
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

#include "viewer/colormap.h"
#include "viewer/isoline_set.h"
#include "viewer/palette.h"

namespace {
using namespace hcut::view;

int fail(const std::string& m) {
  std::fprintf(stderr, "png_check: FAIL: %s\n", m.c_str());
  return 1;
}

struct Image {
  int w = 0, h = 0;
  unsigned char* px = nullptr;
  glm::vec3 at(int x, int y) const {
    const unsigned char* p = px + 4 * (static_cast<std::size_t>(y) * w + x);
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
  }
};

bool near(const glm::vec3& a, const glm::vec3& b, float tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

bool is_background(const glm::vec3& c) { return near(c, palette::kBackground, 6.0f / 255.0f); }

// A lit colour-map pixel is c(t) scaled by the shading factor (plus a little specular): find t
// whose colour, best scaled, explains the pixel. Returns -1 when none does.
float colormap_t(const glm::vec3& p) {
  float best_t = -1, best_err = 0.035f;
  for (int i = 0; i <= 64; ++i) {
    const float t = i / 64.0f;
    const glm::vec3 c = distance_colormap(t);
    const float k = glm::dot(p, c) / glm::dot(c, c);
    if (k < 0.3f || k > 1.25f) continue;
    const float err = glm::length(p - k * c);
    if (err < best_err) {
      best_err = err;
      best_t = t;
    }
  }
  return best_t;
}

int check_field(const Image& im) {
  long non_bg = 0, low = 0, mid = 0, high = 0;
  for (int y = 0; y < im.h; y += 2)
    for (int x = 0; x < im.w; x += 2) {
      const glm::vec3 c = im.at(x, y);
      if (is_background(c)) continue;
      ++non_bg;
      const float t = colormap_t(c);
      if (t < 0) continue;
      (t < 0.33f ? low : t < 0.66f ? mid : high)++;
    }
  const long total = static_cast<long>(im.w / 2) * (im.h / 2);
  std::printf("png_check: field: %ld of %ld sampled pixels drawn; colour map low %ld, mid %ld, high %ld\n", non_bg,
              total, low, mid, high);
  if (non_bg < total / 50) return fail("picture is (nearly) blank");
  const long need = std::max(20L, non_bg / 200);
  if (low < need || mid < need || high < need) return fail("the geodesic colour map is not present over its range");
  return 0;
}

long count_colour(const Image& im, int x0, int x1, int y0, int y1, const glm::vec3& colour) {
  long n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (near(im.at(x, y), colour, 0.12f)) ++n;
  return n;
}

int check_compare(const Image& im) {
  // Leave out the legend (top) and the numbers (bottom): only the 3D views count.
  const int y0 = 70, y1 = im.h - 120;
  if (y1 <= y0) return fail("picture too small for the compare check");
  const long left_yellow = count_colour(im, 0, im.w / 2, y0, y1, palette::kCutGu2002);
  const long right_red = count_colour(im, im.w / 2, im.w, y0, y1, palette::kCutCrossing);
  const long left_red = count_colour(im, 0, im.w / 2, y0, y1, palette::kCutCrossing);
  const long right_yellow = count_colour(im, im.w / 2, im.w, y0, y1, palette::kCutGu2002);
  std::printf("png_check: compare: left yellow %ld, right red %ld (left red %ld, right yellow %ld)\n", left_yellow,
              right_red, left_red, right_yellow);
  if (left_yellow < 40) return fail("left half (original method) shows no yellow cut");
  if (right_red < 40) return fail("right half (paths crossing) shows no red cut");
  return 0;
}

// --compare tree-cotree,greedy-basis: left cyan, right magenta, and neither half the other's colour.
int check_compare_trees(const Image& im) {
  const int y0 = 70, y1 = im.h - 120;
  if (y1 <= y0) return fail("picture too small for the compare check");
  const long left = count_colour(im, 0, im.w / 2, y0, y1, palette::kCutTreeCotree);
  const long right = count_colour(im, im.w / 2, im.w, y0, y1, palette::kCutGreedyBasis);
  const long left_other = count_colour(im, 0, im.w / 2, y0, y1, palette::kCutGreedyBasis);
  const long right_other = count_colour(im, im.w / 2, im.w, y0, y1, palette::kCutTreeCotree);
  std::printf("png_check: compare-trees: left cyan %ld, right magenta %ld (left magenta %ld, right cyan %ld)\n", left,
              right, left_other, right_other);
  if (left < 40) return fail("left half (tree-cotree) shows no cyan cut");
  if (right < 40) return fail("right half (greedy basis) shows no magenta cut");
  if (left_other > left / 4 || right_other > right / 4) return fail("the halves show each other's cut colours");
  return 0;
}

int check_uv(const Image& im) {
  // The map is everything drawn in the view (left of the colour bar's strip, above the caption);
  // its bounding box is the square (with the small bulges of lifted boundary runs).
  int x0 = im.w, x1 = -1, y0 = im.h, y1 = -1;
  for (int y = 0; y < im.h - 120; ++y)
    for (int x = 0; x < im.w - 160; ++x)
      if (!is_background(im.at(x, y))) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  if (x1 < 0) return fail("no UV map drawn");
  const int bw = x1 - x0, bh = y1 - y0;
  std::printf("png_check: uv: map box %dx%d at (%d, %d)\n", bw, bh, x0, y0);
  if (bw < 100 || bh < 100) return fail("UV layout too small");
  if (std::abs(bw - bh) > 0.12 * std::max(bw, bh)) return fail("UV layout of a square parameterization is not square");
  // Inside (away from the boundary's bulges), every pixel belongs to a triangle.
  const int mx = bw / 8, my = bh / 8;
  long inside = 0, empty = 0;
  for (int y = y0 + my; y < y1 - my; ++y)
    for (int x = x0 + mx; x < x1 - mx; ++x) {
      ++inside;
      if (is_background(im.at(x, y))) ++empty;
    }
  std::printf("png_check: uv: %ld of %ld pixels inside the square are empty\n", empty, inside);
  if (empty > inside / 200) return fail("the parameterization does not fill the square");
  return 0;
}

// The sidebar "x,y,w,h,panel" is drawn: mostly ImGui's window background (its dark style's, not the
// separator colour beneath the windows) with text on it.
int check_panel(const Image& im, int x, int y, int w, int h) {
  const glm::vec3 window_bg(15.0f / 255.0f);  // ImGui::StyleColorsDark's WindowBg, opaque
  long bg = 0, text = 0;
  for (int yy = y; yy < y + h; ++yy)
    for (int xx = x; xx < x + w; ++xx) {
      const glm::vec3 c = im.at(xx, yy);
      if (near(c, window_bg, 0.5f / 255.0f)) ++bg;
      if (std::min(c.r, std::min(c.g, c.b)) > 0.75f) ++text;
    }
  const long all = long(w) * h;
  std::printf("png_check: panel %dx%d at (%d, %d): %ld window background, %ld text pixels of %ld\n", w, h, x, y, bg,
              text, all);
  if (bg < all / 4) return fail("the panel's window background is missing");
  if (text < all / 200) return fail("the panel shows (nearly) no text");
  return 0;
}

// views: each rectangle "x,y,w,h,3d|uv" (pixels, y down) holds a drawn model that lies wholly inside
// it (a ring of 3 pixels along its border is all background: nothing is cut off, nothing covers it),
// and a 3D view's model fills at least 65% of the view's height or width (Fit frames it at 80%);
// a rectangle "x,y,w,h,panel" is the sidebar (check_panel).
int check_views(const Image& im, int argc, char** argv) {
  if (argc < 5) return fail("views: no rectangles given");
  for (int i = 4; i < argc; ++i) {
    int x = 0, y = 0, w = 0, h = 0;
    char kind[8] = {0};
    if (std::sscanf(argv[i], "%d,%d,%d,%d,%7s", &x, &y, &w, &h, kind) != 5)
      return fail(std::string("bad view ") + argv[i]);
    if (x < 0 || y < 0 || w < 20 || h < 20 || x + w > im.w || y + h > im.h)
      return fail(std::string("view outside the picture: ") + argv[i]);
    if (std::string(kind) == "panel") {
      if (check_panel(im, x, y, w, h) != 0) return 1;
      continue;
    }
    int sx0 = im.w, sx1 = -1, sy0 = im.h, sy1 = -1;
    long ring = 0, drawn = 0;
    for (int yy = y; yy < y + h; ++yy)
      for (int xx = x; xx < x + w; ++xx) {
        if (is_background(im.at(xx, yy))) continue;
        const bool on_ring = xx < x + 3 || xx >= x + w - 3 || yy < y + 3 || yy >= y + h - 3;
        if (on_ring) {
          ++ring;
          continue;
        }
        ++drawn;
        sx0 = std::min(sx0, xx), sx1 = std::max(sx1, xx), sy0 = std::min(sy0, yy), sy1 = std::max(sy1, yy);
      }
    const double fill_h = sx1 < 0 ? 0.0 : double(sy1 - sy0 + 1) / h, fill_w = sx1 < 0 ? 0.0 : double(sx1 - sx0 + 1) / w;
    std::printf(
        "png_check: view %d (%s) %dx%d at (%d, %d): %ld pixels drawn, %ld on its border ring; model fills %.0f%% "
        "of its height, %.0f%% of its width\n",
        i - 4, kind, w, h, x, y, drawn, ring, 100 * fill_h, 100 * fill_w);
    if (drawn < long(w) * h / 100) return fail("view " + std::to_string(i - 4) + " shows (nearly) nothing");
    if (ring > 0)
      return fail("view " + std::to_string(i - 4) + ": the model (or something over it) reaches the view's border");
    if (std::string(kind) == "3d" && std::max(fill_h, fill_w) < 0.65)
      return fail("view " + std::to_string(i - 4) + ": the model fills less than 65% of the view");
  }
  return 0;
}

// A pixel that is neither blue nor red but a mix of the two (t in [0.2, 0.8]).
bool is_blue_red_blend(const glm::vec3& p) {
  for (int i = 4; i <= 16; ++i) {
    const glm::vec3 m = glm::mix(palette::kBlue, palette::kRed, i / 20.0f);
    if (near(p, m, 0.06f)) return true;
  }
  return false;
}

int check_classes(const Image& im) {
  long blue = 0, red = 0, blend = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const glm::vec3 c = im.at(x, y);
      if (near(c, palette::kBlue, 0.06f))
        ++blue;
      else if (near(c, palette::kRed, 0.06f))
        ++red;
      else if (is_blue_red_blend(c))
        ++blend;
    }
  std::printf("png_check: classes: blue %ld, red %ld, blue-red blends %ld pixels\n", blue, red, blend);
  if (blue < 40 || red < 40) return fail("blue or red class lines missing");
  if (blend > 0) return fail("blue and red lines blend into a colour the legend does not have");
  return 0;
}
// Discs of the candidates' colour: 4-connected blobs of at least 8 such pixels.
int check_candidates(const Image& im) {
  std::vector<int> seen(static_cast<std::size_t>(im.w) * im.h, 0);
  auto is_candidate = [&](int x, int y) { return near(im.at(x, y), palette::kCandidate, 0.06f); };
  int discs = 0;
  long pixels = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      if (seen[y * im.w + x] || !is_candidate(x, y)) continue;
      std::vector<std::pair<int, int>> stack{{x, y}};
      seen[y * im.w + x] = 1;
      int size = 0;
      while (!stack.empty()) {
        const auto [px, py] = stack.back();
        stack.pop_back();
        ++size;
        const int nx[4] = {px - 1, px + 1, px, px}, ny[4] = {py, py, py - 1, py + 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= im.w || ny[k] >= im.h) continue;
          int& s = seen[ny[k] * im.w + nx[k]];
          if (s || !is_candidate(nx[k], ny[k])) continue;
          s = 1;
          stack.emplace_back(nx[k], ny[k]);
        }
      }
      pixels += size;
      if (size >= 8) ++discs;
    }
  std::printf("png_check: candidates: %d discs, %ld pixels of the candidates' colour\n", discs, pixels);
  if (discs < 2) return fail("fewer than two suggest-v_s candidates are marked");
  return 0;
}
// The half [x0, x1) below row `top`: its most common colour is the background; the bounding box of
// the other pixels is the image, which must be a filled square.
int check_gim_half(const Image& im, int x0, int x1, int top, const char* name) {
  auto key = [&](int x, int y) {
    const unsigned char* p = im.px + 4 * (static_cast<std::size_t>(y) * im.w + x);
    return (p[0] << 16) | (p[1] << 8) | p[2];
  };
  std::vector<std::pair<int, int>> counts;  // colour, pixels (few distinct colours dominate)
  std::vector<int> keys;
  keys.reserve(static_cast<std::size_t>(x1 - x0) * (im.h - top));
  for (int y = top; y < im.h; ++y)
    for (int x = x0; x < x1; ++x) keys.push_back(key(x, y));
  std::sort(keys.begin(), keys.end());
  int bg = keys.empty() ? 0 : keys[0], best = 0;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    if (static_cast<int>(j - i) > best) best = static_cast<int>(j - i), bg = keys[i];
    i = j;
  }
  const glm::vec3 bgc(((bg >> 16) & 255) / 255.0f, ((bg >> 8) & 255) / 255.0f, (bg & 255) / 255.0f);
  auto is_bg = [&](int x, int y) { return near(im.at(x, y), bgc, 3.0f / 255.0f); };
  // The image's rows: the longest run of rows mostly drawn (text rows are mostly background).
  int run_start = -1, by0 = -1, by1 = -2;
  for (int y = top; y <= im.h; ++y) {
    int drawn = 0;
    if (y < im.h)
      for (int x = x0; x < x1; ++x) drawn += is_bg(x, y) ? 0 : 1;
    const bool full = y < im.h && drawn * 2 >= (x1 - x0);
    if (full && run_start < 0) run_start = y;
    if (!full && run_start >= 0) {
      if (y - run_start > by1 - by0 + 1) by0 = run_start, by1 = y - 1;
      run_start = -1;
    }
  }
  if (by0 < 0) return fail(std::string(name) + ": no image drawn");
  int bx0 = x1, bx1 = -1;
  for (int y = by0; y <= by1; ++y)
    for (int x = x0; x < x1; ++x)
      if (!is_bg(x, y)) bx0 = std::min(bx0, x), bx1 = std::max(bx1, x);
  const int w = bx1 - bx0 + 1, h = by1 - by0 + 1;
  long holes = 0;
  for (int y = by0; y <= by1; ++y)
    for (int x = bx0; x <= bx1; ++x)
      if (is_bg(x, y)) ++holes;
  const int room = std::min(x1 - x0, im.h - top);
  std::printf("png_check: gim %s: image %dx%d at (%d, %d), %ld background pixels inside, room %d\n", name, w, h, bx0,
              by0, holes, room);
  if (std::abs(w - h) > std::max(w, h) / 25) return fail(std::string(name) + ": the drawn region is not a square");
  if (std::max(w, h) < room * 4 / 5) return fail(std::string(name) + ": the image is smaller than 80% of its room");
  if (holes > long(w) * h / 200) return fail(std::string(name) + ": the square is not filled");
  return 0;
}

int check_gim(const Image& im) {
  // Below the title bar, size choice and the method's name; inside the window's border.
  const int top = 60, border = 4;
  Image inner = im;
  inner.h = im.h - border;
  if (check_gim_half(inner, border, im.w / 2, top, "left")) return 1;
  return check_gim_half(inner, im.w / 2, im.w - border, top, "right");
}
// The exact isolines' check inside columns [x0, x1) of the picture (`what` names them).
int check_exact_isolines_in(const Image& im, int x0, int x1, const char* what) {
  const glm::ivec3 want = glm::ivec3(glm::round(kExactIsolineColour * 255.0f));
  long drawn = 0, lines = 0;
  int rows = 0;
  for (int y = 0; y < im.h; ++y) {
    bool row = false;
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = im.px + 4 * (static_cast<std::size_t>(y) * im.w + x);
      if (!is_background(im.at(x, y))) ++drawn;
      if (std::abs(p[0] - want.r) <= 1 && std::abs(p[1] - want.g) <= 1 && std::abs(p[2] - want.b) <= 1) {
        ++lines;
        row = true;
      }
    }
    rows += row ? 1 : 0;
  }
  std::printf("png_check: isolines (%s): %ld pixels of the exact isolines' colour in %d rows (%ld drawn)\n", what,
              lines, rows, drawn);
  if (drawn < static_cast<long>(x1 - x0) * im.h / 50) return fail(std::string(what) + ": picture is (nearly) blank");
  if (lines < std::max(500L, drawn / 200))
    return fail(std::string(what) + ": no exact isolines drawn (too few pixels of their colour)");
  if (rows < im.h / 5) return fail(std::string(what) + ": the exact isolines' colour is not spread over the model");
  return 0;
}

int check_exact_isolines(const Image& im) { return check_exact_isolines_in(im, 0, im.w, "picture"); }

// Both halves (the two views side by side) hold exact isolines.
int check_exact_isolines_pair(const Image& im) {
  const int left = check_exact_isolines_in(im, 0, im.w / 2, "left view");
  const int right = check_exact_isolines_in(im, im.w / 2, im.w, "right view");
  return left != 0 ? left : right;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || (argc > 4 && std::string(argv[3]) != "views")) {
    std::fprintf(stderr,
                 "usage: png_check FILE WxH "
                 "field|compare|compare-trees|uv|classes|candidates|gim|isolines|isolines-pair | views "
                 "x,y,w,h,3d|uv...\n");
    return 2;
  }
  int w = 0, h = 0;
  if (std::sscanf(argv[2], "%dx%d", &w, &h) != 2) return fail("bad size argument");
  Image im;
  int channels = 0;
  im.px = stbi_load(argv[1], &im.w, &im.h, &channels, 4);
  if (!im.px) return fail(std::string(argv[1]) + ": cannot read PNG");
  if (im.w != w || im.h != h)
    return fail("size " + std::to_string(im.w) + "x" + std::to_string(im.h) + ", expected " + argv[2]);
  const std::string mode = argv[3];
  const int rc = mode == "field"           ? check_field(im)
                 : mode == "compare"       ? check_compare(im)
                 : mode == "compare-trees" ? check_compare_trees(im)
                 : mode == "uv"            ? check_uv(im)
                 : mode == "classes"       ? check_classes(im)
                 : mode == "candidates"    ? check_candidates(im)
                 : mode == "gim"           ? check_gim(im)
                 : mode == "isolines"      ? check_exact_isolines(im)
                 : mode == "isolines-pair" ? check_exact_isolines_pair(im)
                 : mode == "views"         ? check_views(im, argc, argv)
                                           : fail("unknown mode");
  stbi_image_free(im.px);
  if (rc == 0) std::printf("png_check: PASS %s\n", argv[1]);
  return rc;
}
