// The file seam: whole-file reads into caller-owned memory and atomic whole-file writes, for the build phase and
// the command line (the run phase never touches files). Errors are values carrying errno-style reasons.
#pragma once

#include <cstddef>

namespace hal {

// Outcome of a file operation; `reason` is a static lower-case phrase ("no such file", "permission denied", ...).
struct FileResult {
  bool ok;
  const char* reason;
};

// Stores the size in bytes of the regular file at `path` into `size`.
FileResult file_size(const char* path, std::size_t* size);

// Reads exactly `size` bytes from the start of the file at `path` into `buffer` (caller-owned, at least `size`
// bytes); fails with "file changed size while reading" if the file is shorter or longer than `size`.
FileResult read_file(const char* path, char* buffer, std::size_t size);

// Writes `size` bytes to `path` atomically: a temporary file beside it is written, flushed to disk and renamed
// over `path` and the folder flushed, so a reader sees the old content or the new, never a part, even after a power
// cut. The temporary is removed on failure; temporaries of the same path left by killed writers (whose process is
// gone) are removed after a success.
FileResult write_file_atomically(const char* path, const char* bytes, std::size_t size);

}  // namespace hal
