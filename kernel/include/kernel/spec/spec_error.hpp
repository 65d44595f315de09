// SpecError and Loaded<T>: the value a loader returns, either the result or one line that names the file, the
// place in it (a JSON path such as `roads[3].lanes[0].maxSpeed`, or a row and column) and what was expected.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace kernel::spec {

// One-line description of why an input was refused, ready to print after "imin: error: ".
struct SpecError {
  std::string message;
};

// Either a loaded T or the SpecError that stopped it.
template <class T>
class Loaded {
 public:
  Loaded(T value) : content_(std::move(value)) {}           // NOLINT(google-explicit-constructor)
  Loaded(SpecError error) : content_(std::move(error)) {}   // NOLINT(google-explicit-constructor)

  // Whether loading succeeded.
  bool ok() const { return std::holds_alternative<T>(content_); }
  // The loaded value; only when ok().
  const T& value() const& { return std::get<T>(content_); }
  T&& value() && { return std::get<T>(std::move(content_)); }
  // The refusal; only when !ok().
  const SpecError& error() const { return std::get<SpecError>(content_); }

 private:
  std::variant<T, SpecError> content_;
};

}  // namespace kernel::spec
