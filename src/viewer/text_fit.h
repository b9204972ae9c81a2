// Fitting a line of text into a width: cut in the middle with "..." (both the start and the end of
// a path or message stay readable). The width of a text is measured by the caller (ImGui's font in
// the viewer), so this is GL-free and testable.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace hcut::view {

using TextWidth = std::function<float(std::string_view)>;

// `text` if it fits into max_width, else the longest "head...tail" that does (at least "...").
// Cuts only between UTF-8 code points.
std::string elide_middle(std::string_view text, float max_width, const TextWidth& width);

}  // namespace hcut::view
