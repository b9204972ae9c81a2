// hcut: command-line front end (contract: ../shared/NOTES.md §2).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/huge_page_malloc.h"
#include "hcut_version.h"
#include "mesh/errors.h"

namespace hcut::cli {

std::map<std::string, Command>& command_registry() {
  static std::map<std::string, Command> registry;  // constructed on first use by any registrar
  return registry;
}

bool wants_help(int argc, char** argv) {
  for (int i = 0; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return false;
}

}  // namespace hcut::cli

namespace {

void print_usage(std::FILE* to) {
  std::fputs("usage: hcut <command> [options]\n\ncommands:\n", to);
  for (const auto& [name, command] : hcut::cli::command_registry())
    std::fprintf(to, "  %-10s %s\n", name.c_str(), command.summary.c_str());
  std::fputs("\n'hcut <command> --help' describes each command; 'hcut --version' prints the version.\n", to);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hcut::cli;
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    print_usage(stdout);
    return 0;
  }
  if (command == "--version") {
    std::printf("hcut %s\n", HCUT_VERSION);
    return 0;
  }
  const auto it = command_registry().find(command);
  if (it == command_registry().end()) {
    std::fprintf(stderr, "hcut: error: unknown command '%s'\n", command.c_str());
    print_usage(stderr);
    return 2;
  }
  restart_with_huge_page_malloc(argv);
  try {
    return it->second.run(argc - 2, argv + 2);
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
