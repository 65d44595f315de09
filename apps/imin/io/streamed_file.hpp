// StreamedFile: an output file written as a run goes, in bounded memory, and published atomically at its end
// (hal::AtomicFileWriter): bytes gather in a fixed buffer that is written out whenever it fills, and commit()
// makes the whole file appear at once. Until then readers see the old file, or none; an error, an exception or a
// kill leaves no part of it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "hal/file.hpp"

namespace imin_app {

class StreamedFile {
 public:
  // Opens the temporary of `path`, or throws "<path>: cannot write: <reason>".
  explicit StreamedFile(std::string path);

  // Room for at least `bytes` bytes (at most the buffer's size, 1 MiB) at the returned pointer, writing the buffer
  // out first when it has less room; follow with advance() by what was used.
  char* reserve(std::size_t bytes);
  // Counts `bytes` written at the pointer reserve() returned.
  void advance(std::size_t bytes) { used_ += bytes; }
  // Appends `text` (of any length).
  void append(std::string_view text);

  // Writes out the rest, flushes and renames the file into place, or throws "<path>: cannot write: <reason>".
  void commit();

  // The file's final path.
  const std::string& path() const { return path_; }
  // Bytes appended so far.
  std::size_t size() const { return written_ + used_; }

  static constexpr std::size_t kBufferBytes = 1 << 20;

 private:
  void write_out();

  std::string path_;
  hal::AtomicFileWriter writer_;
  std::unique_ptr<char[]> buffer_;
  std::size_t used_ = 0;
  std::size_t written_ = 0;
};

}  // namespace imin_app
