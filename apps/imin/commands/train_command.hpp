// `imin train`: learns a driving policy from an expert's trajectories and writes it as a float32 .imn model.
// Methods built so far: gail (TRPO generator, discriminator on the expert's sparse points, or dense with
// --expert-points dense) and bc (Beta maximum likelihood on them). Each iteration prints a line (a rewritten one on
// a terminal), is appended to `<out>.train.log` with the command and the inputs' hashes, and is checkpointed to
// `<out>.ckpt` (gail), all written atomically; `--resume` continues from the checkpoint bit for bit.
#pragma once

namespace CLI {
class App;
}

namespace imin_app {

// Adds the `train` subcommand to `app`.
void add_train_command(CLI::App& app);

}  // namespace imin_app
