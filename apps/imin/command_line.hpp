// The imin command line: one subcommand per user task of DESIGN.md section 1.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace imin_app {

// Registers every subcommand of imin on `app`; a subcommand that this build does not have yet says so when run.
void add_commands(CLI::App& app);

// Parses `argv`, runs the chosen subcommand and returns the process exit status (0 success, 1 failure, 2 usage).
int run_command_line(int argc, char** argv);

}  // namespace imin_app
