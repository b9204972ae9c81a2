// The hcut subcommands, one file each (cmd_<name>.cpp). Each file registers its command with a
// static CommandRegistrar, so adding a command never touches main.cpp. A command takes the
// arguments after its name, prints its result on stdout and returns the exit code; errors are thrown
// and mapped by main(): hcut::InputError -> exit 1, cli::UsageError -> exit 2 (both print
// "hcut: error: ...").
#pragma once

#include <map>
#include <string>

namespace hcut::cli {

using CommandFunction = int (*)(int argc, char** argv);

struct Command {
  std::string summary;  // one line for `hcut --help`
  CommandFunction run = nullptr;
};

// All registered commands by name (sorted, for a stable --help).
std::map<std::string, Command>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(const std::string& name, const std::string& summary, CommandFunction run) {
    command_registry()[name] = Command{summary, run};
  }
};

// True when any argument is --help or -h; the command then prints its usage and returns 0.
bool wants_help(int argc, char** argv);

}  // namespace hcut::cli
