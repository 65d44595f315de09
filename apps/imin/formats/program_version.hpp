// The program's version text, as `imin --version` prints it and run.log records it.
#pragma once

#include <string>

namespace imin_app {

// "imin <version> (<build type>, <compiler>)".
std::string version_line();

}  // namespace imin_app
