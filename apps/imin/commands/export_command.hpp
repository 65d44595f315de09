// `imin export`: a model as a C header for a controller, or as a quantized .imn file.
#pragma once

namespace CLI {
class App;
}

namespace imin_app {

// Registers `export` on `app`.
void add_export_command(CLI::App& app);

}  // namespace imin_app
