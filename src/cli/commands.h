// The hcut subcommands, one file each (cmd_<name>.cpp). Each takes the arguments after its name,
// prints its result on stdout and returns the exit code; errors are thrown and mapped by main():
// hcut::InputError -> exit 1, cli::UsageError -> exit 2 (both print "hcut: error: ...").
#pragma once

namespace hcut::cli {

int cmd_info(int argc, char** argv);
int cmd_generate(int argc, char** argv);
int cmd_geodesic(int argc, char** argv);
int cmd_cut(int argc, char** argv);
int cmd_bench(int argc, char** argv);

// True when the first argument is --help or -h; the command then prints its usage and returns 0.
bool wants_help(int argc, char** argv);

}  // namespace hcut::cli
