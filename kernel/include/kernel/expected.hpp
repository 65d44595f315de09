// Expected<T> and Error: the one result type of every fallible operation above nn/ (loaders, the model builder,
// the quantizer, the learner's checkpoints, the command line): either the value or one line that names the file,
// the place in it (a JSON path such as `roads[3].lanes[0].maxSpeed`, a row and column, a layer) and what was
// expected. nn/ itself cannot allocate a string and reports through nn::ModelError; its callers wrap that here.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace kernel {

// One-line description of why an operation was refused, ready to print after "imin: error: ".
struct Error {
  std::string message;
  // The same error placed inside `context` (a file name, a flag): "<context>: <message>".
  Error within(const std::string& context) const { return Error{context + ": " + message}; }
};

// Either a T or the Error that stopped it.
template <class T>
class Expected {
 public:
  Expected(T value) : content_(std::move(value)) {}       // NOLINT(google-explicit-constructor)
  Expected(Error error) : content_(std::move(error)) {}   // NOLINT(google-explicit-constructor)

  // Whether the operation succeeded.
  bool ok() const { return std::holds_alternative<T>(content_); }
  // The value; only when ok().
  const T& value() const& { return std::get<T>(content_); }
  T& value() & { return std::get<T>(content_); }
  T&& value() && { return std::get<T>(std::move(content_)); }
  // The refusal; only when !ok().
  const Error& error() const { return std::get<Error>(content_); }

 private:
  std::variant<T, Error> content_;
};

// The result of an operation that returns nothing but may fail.
template <>
class Expected<void> {
 public:
  Expected() = default;
  Expected(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT(google-explicit-constructor)

  // Whether the operation succeeded.
  bool ok() const { return ok_; }
  // The refusal; only when !ok().
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace kernel
