#include "hcut_version.h"

namespace hcut {

const char* library_version() { return HCUT_VERSION; }

}  // namespace hcut
