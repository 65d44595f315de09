// The imin command line: global flags, the subcommand table and the mapping of failures to exit statuses.
#include "command_line.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <stdexcept>

#include "commands/eval_command.hpp"
#include "commands/experiment_command.hpp"
#include "commands/export_command.hpp"
#include "commands/interpolate_command.hpp"
#include "commands/simulate_command.hpp"
#include "commands/train_command.hpp"
#include "formats/program_version.hpp"
#include "io/interruption.hpp"

namespace imin_app {
namespace {

// Exit status of a command line CLI11 cannot parse.
constexpr int kUsageError = 2;
}  // namespace

void add_commands(CLI::App& app) {
  add_simulate_command(app);
  add_replay_command(app);
  add_export_command(app);
  add_train_command(app);
  add_eval_command(app);
  add_interpolate_command(app);
  add_experiment_command(app);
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
  } catch (const Interrupted& stopped) {
    std::fprintf(stderr, "imin: interrupted by %s: %s\n", signal_name(stopped.signal()).c_str(), stopped.what());
    return 128 + stopped.signal();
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
