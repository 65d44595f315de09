// Writing a whole output file atomically from the command line, into a folder made when missing (a reader sees the old
// file or the new one, never a part): hal's atomic write, with the failure thrown as one line naming the path.
#pragma once

#include <string>

namespace imin_app {

// Writes `bytes` to `path` atomically; throws "<path>: cannot write: <reason>".
void write_file_or_throw(const std::string& path, const std::string& bytes);

// Makes the folder `path` goes into when it is missing; throws "<folder>: cannot create the output folder: ...".
void create_parent_folder(const std::string& path);

}  // namespace imin_app
