// Where the panel's "Save screenshot" and "Export" write: the chosen name made absolute (relative
// names are in the folder hcut-view started in), and never over an existing file: the first free
// name of the form stem-2.ext, stem-3.ext, ... GL-free.
#pragma once

#include <filesystem>

namespace hcut::view {

// Throws std::runtime_error naming the path when no free name is found (stem-2 .. stem-9999 all taken).
std::filesystem::path unique_output_path(const std::filesystem::path& chosen);

}  // namespace hcut::view
