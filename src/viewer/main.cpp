// hcut-view: the interactive viewer, and its headless screenshot mode (NOTES.md §2).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "hcut_version.h"
#include "viewer/app.h"
#include "viewer/view_options.h"

int main(int argc, char** argv) {
  using namespace hcut::view;
  if (argc == 2 && std::string(argv[1]) == "--version") {
    std::printf("hcut-view %s\n", HCUT_VERSION);
    return 0;
  }
  ViewOptions options;
  try {
    options = parse_view_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hcut-view: error: %s\n%s", e.what(), view_usage());
    return 2;
  }
  if (options.help) {
    std::fputs(view_usage(), stdout);
    return 0;
  }
  try {
    App app(options);
    return app.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hcut-view: error: %s\n", e.what());
    return 1;
  }
}
