#include "io/streamed_file.hpp"

#include <cstring>
#include <stdexcept>

#include "hal/fatal.hpp"

namespace imin_app {

StreamedFile::StreamedFile(std::string path) : path_(std::move(path)), buffer_(new char[kBufferBytes]) {
  const hal::FileResult opened = writer_.open(path_.c_str());
  if (!opened.ok) throw std::runtime_error(path_ + ": cannot write: " + opened.reason);
}

void StreamedFile::write_out() {
  if (used_ == 0) return;
  const hal::FileResult result = writer_.write(buffer_.get(), used_);
  if (!result.ok) throw std::runtime_error(path_ + ": cannot write: " + result.reason);
  written_ += used_;
  used_ = 0;
}

char* StreamedFile::reserve(std::size_t bytes) {
  IMIN_ASSERT(bytes <= kBufferBytes, "a reservation larger than the buffer");
  if (kBufferBytes - used_ < bytes) write_out();
  return buffer_.get() + used_;
}

void StreamedFile::append(std::string_view text) {
  while (!text.empty()) {
    if (used_ == kBufferBytes) write_out();
    const std::size_t piece = std::min(text.size(), kBufferBytes - used_);
    std::memcpy(buffer_.get() + used_, text.data(), piece);
    used_ += piece;
    text.remove_prefix(piece);
  }
}

void StreamedFile::commit() {
  write_out();
  const hal::FileResult result = writer_.commit();
  if (!result.ok) throw std::runtime_error(path_ + ": cannot write: " + result.reason);
}

}  // namespace imin_app
