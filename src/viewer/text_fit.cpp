#include "viewer/text_fit.h"

namespace hcut::view {
namespace {
bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }
}  // namespace

std::string elide_middle(std::string_view text, float max_width, const TextWidth& width) {
  if (width(text) <= max_width) return std::string(text);
  // Keep n bytes in all, split evenly between head and tail; shrink n until it fits.
  std::string best = "...";
  std::size_t lo = 0, hi = text.size();
  while (lo < hi) {  // the largest n whose "head...tail" fits (width grows with n)
    const std::size_t n = (lo + hi + 1) / 2;
    std::size_t head = (n + 1) / 2, tail = n - head;
    while (head > 0 && head < text.size() && is_continuation(text[head])) --head;
    std::size_t tail_start = text.size() - tail;
    while (tail_start < text.size() && is_continuation(text[tail_start])) ++tail_start;
    std::string s = std::string(text.substr(0, head)) + "..." + std::string(text.substr(tail_start));
    if (width(s) <= max_width) {
      best = std::move(s);
      lo = n;
    } else {
      hi = n - 1;
    }
  }
  return best;
}

}  // namespace hcut::view
