// hcut: command-line front end (contract: ../shared/NOTES.md §2).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "mesh/errors.h"

namespace {

const char* kUsage =
    "usage: hcut <command> [options]\n"
    "\n"
    "commands:\n"
    "  info MESH --json                       vertices, edges, faces, components, boundary loops, genus\n"
    "  generate SHAPE --out MESH [options]     write a generated closed mesh of a chosen genus\n"
    "  geodesic MESH --source V --out DIST.txt exact geodesic distance from vertex V\n"
    "  cut MESH --source V --method M --json   cut into a disk (gu2002 | crossing), parameterize\n"
    "  bench MESH... [--sources V,...]         the paper's Table 1 for these models\n"
    "\n"
    "'hcut <command> --help' describes each command.\n";

}  // namespace

namespace hcut::cli {
bool wants_help(int argc, char** argv) {
  for (int i = 0; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return false;
}
}  // namespace hcut::cli

int main(int argc, char** argv) {
  using namespace hcut::cli;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  int (*run)(int, char**) = nullptr;
  if (command == "info") run = cmd_info;
  else if (command == "generate") run = cmd_generate;
  else if (command == "geodesic") run = cmd_geodesic;
  else if (command == "cut") run = cmd_cut;
  else if (command == "bench") run = cmd_bench;
  if (!run) {
    std::fprintf(stderr, "hcut: error: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
  }
  try {
    return run(argc - 2, argv + 2);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hcut: error: %s (see 'hcut %s --help')\n", e.what(), command.c_str());
    return 2;
  } catch (const hcut::InputError& e) {
    std::fprintf(stderr, "hcut: error: %s\n", e.what());
    return 1;
  } catch (const hcut::Cancelled&) {
    std::fprintf(stderr, "hcut: error: cancelled\n");
    return 1;
  } catch (const hcut::AlgorithmError& e) {
    std::fprintf(stderr, "hcut: error: internal check failed: %s\n", e.what());
    return 3;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "hcut: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hcut: error: %s\n", e.what());
    return 1;
  }
}
