// The command line's one way of turning an error value of the layers below (kernel::Expected) into the exception
// that command_line.cpp prints as one line on stderr with exit status 1.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "kernel/expected.hpp"

namespace imin_app {

// The value of `e`, or throws its error's message (prefixed "<within>: " when `within` is given).
template <class T>
T value_or_throw(kernel::Expected<T> e, const std::string& within = "") {
  if (!e.ok()) throw std::runtime_error(within.empty() ? e.error().message : e.error().within(within).message);
  return std::move(e).value();
}

// The same for an Expected without a value.
inline void value_or_throw(kernel::Expected<void> e, const std::string& within = "") {
  if (!e.ok()) throw std::runtime_error(within.empty() ? e.error().message : e.error().within(within).message);
}

}  // namespace imin_app
