// TextWriter: builds a line of text in a caller's fixed buffer from strings and integers, without the C library's
// printf family (which on newlib-nano links a heap into a controller image). Truncates at the buffer's end and
// always leaves it NUL-terminated; never allocates.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hal {

// Appends to `buffer` (of `size` bytes, size >= 1), keeping it NUL-terminated after every call.
class TextWriter {
 public:
  TextWriter(char* buffer, std::size_t size) : begin_(buffer), at_(buffer), last_(buffer + size - 1) { *at_ = '\0'; }

  // Appends a NUL-terminated string.
  TextWriter& text(const char* s) {
    while (*s != '\0') put(*s++);
    return finish();
  }
  // Appends `value` in decimal, with a minus sign when negative.
  TextWriter& decimal(std::int64_t value) {
    if (value < 0) put('-');
    return digits(value < 0 ? 0u - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value), 10, 1);
  }
  // Appends `value` in lower-case hexadecimal, zero-padded to at least `min_digits` digits.
  TextWriter& hex(std::uint64_t value, int min_digits = 1) { return digits(value, 16, min_digits); }

  // The characters written so far (not counting the NUL).
  std::size_t length() const { return static_cast<std::size_t>(at_ - begin_); }

 private:
  void put(char c) {
    if (at_ < last_) *at_++ = c;
  }
  TextWriter& finish() {
    *at_ = '\0';
    return *this;
  }
  TextWriter& digits(std::uint64_t value, unsigned base, int min_digits) {
    char reversed[64];
    int n = 0;
    do {
      reversed[n++] = "0123456789abcdef"[value % base];
      value /= base;
    } while (value != 0 && n < 64);
    while (n < min_digits && n < 64) reversed[n++] = '0';
    while (n > 0) put(reversed[--n]);
    return finish();
  }

  char* begin_;
  char* at_;
  char* last_;
};

}  // namespace hal
