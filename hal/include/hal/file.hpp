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

// A file written in pieces and published whole: the pieces go to a temporary `<path>.tmp.<pid>` beside it, and
// commit() flushes it to disk and renames it over `path` (then flushes the folder), so a reader sees the old
// content or the new, never a part, even after a power cut or a kill. Without commit() (an error, an exception,
// an abandoned run) the destructor removes the temporary and `path` is untouched. Holds no buffer of its own: the
// caller batches its writes.
class AtomicFileWriter {
 public:
  AtomicFileWriter() = default;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter() { abandon(); }

  // Creates the temporary of `path` (truncating one of this process); fails when one is already open here.
  FileResult open(const char* path);
  // Appends `size` bytes to the temporary, retrying short writes and interruptions, and starts their write to
  // disk in the background.
  FileResult write(const char* bytes, std::size_t size);
  // Flushes, closes and renames the temporary over the path, flushes the folder and removes temporaries of the
  // same path left by killed writers; on failure the temporary is removed. The writer is closed afterwards.
  FileResult commit();
  // Closes and removes the temporary, if one is open; the path is untouched.
  void abandon();
  // Whether a temporary is open.
  bool is_open() const { return descriptor_ >= 0; }

 private:
  int descriptor_ = -1;
  unsigned long long written_ = 0;  // bytes written so far
  char path_[4096] = {};
  char temporary_[4096] = {};
};

// Writes `size` bytes to `path` atomically: a temporary file beside it is written, flushed to disk and renamed
// over `path` and the folder flushed, so a reader sees the old content or the new, never a part, even after a power
// cut. The temporary is removed on failure; temporaries of the same path left by killed writers (whose process is
// gone) are removed after a success.
FileResult write_file_atomically(const char* path, const char* bytes, std::size_t size);

}  // namespace hal
