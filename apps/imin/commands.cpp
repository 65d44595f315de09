// The imin command line: global flags, the subcommand table and the mapping of failures to exit statuses.
#include "commands.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <stdexcept>

#include "eval_command.hpp"
#include "interpolate_command.hpp"
#include "train_command.hpp"
#include "export_command.hpp"
#include "simulate_command.hpp"
#include "version.hpp"

namespace imin_app {
namespace {

// Exit status of a command line CLI11 cannot parse.
constexpr int kUsageError = 2;
// Exit status of a subcommand that exists in the interface but not yet in this build.
constexpr int kNotBuiltYet = 3;

struct PlannedCommand {
  const char* name;
  const char* summary;
  const char* arrives_with;
};

// Subcommands of DESIGN.md section 1 whose implementation lands with a later issue; each one says so plainly.
constexpr PlannedCommand kPlannedCommands[] = {
    {"experiment", "Regenerate the paper's tables and figures over scenarios and seeds", "the experiment runner"},
};

}  // namespace

std::string version_line() {
  return std::string("imin ") + kVersion + " (" + kBuildType + ", " + kCompiler + ")";
}

void add_commands(CLI::App& app) {
  add_simulate_command(app);
  add_replay_command(app);
  add_export_command(app);
  add_train_command(app);
  add_eval_command(app);
  add_interpolate_command(app);
  for (const PlannedCommand& planned : kPlannedCommands) {
    CLI::App* command = app.add_subcommand(planned.name, planned.summary);
    // Until the command exists, accept and ignore its arguments so the message below is what the user sees.
    command->allow_extras();
    command->callback([planned] {
      std::fprintf(stderr, "imin %s: not available in imin %s; it arrives with %s\n", planned.name, kVersion,
                   planned.arrives_with);
      throw CLI::RuntimeError(kNotBuiltYet);
    });
  }
}

int run_command_line(int argc, char** argv) {
  CLI::App app{"imin: learn how vehicles drive from sparse trajectory data, and simulate it", "imin"};
  app.set_version_flag("--version", version_line(), "Print the version and exit");
  app.require_subcommand(0, 1);
  add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& stopped) {
    return stopped.get_exit_code();  // a subcommand that already said why it stopped
  } catch (const CLI::ParseError& error) {
    // CLI11 prints help or the version (success) or the usage error itself.
    return app.exit(error) == 0 ? 0 : kUsageError;
  } catch (const std::runtime_error& error) {
    std::fprintf(stderr, "imin: error: %s\n", error.what());
    return 1;
  }
  if (app.get_subcommands().empty()) {
    std::fputs(app.help().c_str(), stdout);
  }
  return 0;
}

}  // namespace imin_app
