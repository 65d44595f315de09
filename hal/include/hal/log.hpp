// The log seam: levelled, printf-style messages to the platform's sink, with format strings removable at build time.
#pragma once

#include <cstdarg>
#include <cstddef>

namespace hal {

// Severity of a log message, lowest first.
enum class LogLevel : int { debug = 0, info = 1, warning = 2, error = 3 };

// Longest message the sink receives, in bytes including the terminating NUL; longer messages are truncated.
inline constexpr std::size_t kLogLineBytes = 256;

// Returns the lower-case name of `level` ("debug", "info", "warning", "error"); a static string.
const char* log_level_name(LogLevel level);

// Writes one finished message (no trailing newline) to the platform's sink; never allocates.
void log_write(LogLevel level, const char* message);

// Formats printf-style into a stack buffer of kLogLineBytes and writes it with log_write; never allocates.
void log_format(LogLevel level, const char* format, ...) __attribute__((format(printf, 2, 3)));

// The va_list form of log_format.
void log_vformat(LogLevel level, const char* format, va_list arguments);

}  // namespace hal

// Messages below IMIN_LOG_MIN_LEVEL (0 debug .. 3 error, 4 none) are compiled out: their format strings do not
// reach the binary. The disabled form keeps its arguments in an unevaluated operand, so the compiler still checks
// the format and the arguments count as used, yet emits nothing.
#ifndef IMIN_LOG_MIN_LEVEL
#define IMIN_LOG_MIN_LEVEL 0
#endif

#define IMIN_LOG_DISABLED_(...) ((void)sizeof((::hal::log_format(::hal::LogLevel::debug, __VA_ARGS__), 0)))

#if IMIN_LOG_MIN_LEVEL <= 0
#define IMIN_LOG_DEBUG(...) ::hal::log_format(::hal::LogLevel::debug, __VA_ARGS__)
#else
#define IMIN_LOG_DEBUG(...) IMIN_LOG_DISABLED_(__VA_ARGS__)
#endif
#if IMIN_LOG_MIN_LEVEL <= 1
#define IMIN_LOG_INFO(...) ::hal::log_format(::hal::LogLevel::info, __VA_ARGS__)
#else
#define IMIN_LOG_INFO(...) IMIN_LOG_DISABLED_(__VA_ARGS__)
#endif
#if IMIN_LOG_MIN_LEVEL <= 2
#define IMIN_LOG_WARNING(...) ::hal::log_format(::hal::LogLevel::warning, __VA_ARGS__)
#else
#define IMIN_LOG_WARNING(...) IMIN_LOG_DISABLED_(__VA_ARGS__)
#endif
#if IMIN_LOG_MIN_LEVEL <= 3
#define IMIN_LOG_ERROR(...) ::hal::log_format(::hal::LogLevel::error, __VA_ARGS__)
#else
#define IMIN_LOG_ERROR(...) IMIN_LOG_DISABLED_(__VA_ARGS__)
#endif
