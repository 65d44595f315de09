#include "formats/program_version.hpp"

#include "version.hpp"

namespace imin_app {

std::string version_line() { return std::string("imin ") + kVersion + " (" + kBuildType + ", " + kCompiler + ")"; }

}  // namespace imin_app
