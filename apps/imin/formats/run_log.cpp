#include "formats/run_log.hpp"

#include "kernel/canonical_hash.hpp"

#include <charconv>
#include <cstring>
#include <sstream>
#include <string_view>

namespace imin_app {
namespace {

constexpr const char* kFormatTag = "imin-run-log 1";

bool parse_hex(const std::string& text, std::uint64_t* value) {
  if (text.size() != 16) return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), *value, 16);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

}  // namespace

std::string hex(std::uint64_t value) {
  char text[17];
  kernel::format_hash_hex(value, text);
  return text;
}

std::string format_run_log_header(const RunLog& log) {
  std::string out;
  const auto line = [&out](std::initializer_list<std::string_view> words) {
    bool first = true;
    for (const std::string_view word : words) {
      if (!first) out.push_back(' ');
      out.append(word);
      first = false;
    }
    out.push_back('\n');
  };
  out.append(kFormatTag).push_back('\n');
  line({"version", log.version});
  for (const auto& [key, value] : run_spec_fields(log.spec)) line({key, value});
  for (const auto& [path, hash] : log.inputs) line({"input", hex(hash), path});
  return out;
}

char* write_run_log_step(std::size_t step, const kernel::StateDigest& digest, char* out) {
  std::memcpy(out, "step ", 5);
  out = std::to_chars(out + 5, out + 5 + 20, step).ptr;
  const auto put_hash = [&out](std::uint64_t hash) {
    char text[17];
    kernel::format_hash_hex(hash, text);
    *out++ = ' ';
    std::memcpy(out, text, 16);
    out += 16;
  };
  put_hash(digest.total);
  for (const std::uint64_t field : digest.fields) put_hash(field);
  *out++ = '\n';
  return out;
}

std::string format_run_log(const RunLog& log) {
  std::string out = format_run_log_header(log);
  out.reserve(out.size() + log.steps.size() * kRunLogStepMaxBytes + 4);
  char line[kRunLogStepMaxBytes];
  for (std::size_t k = 0; k < log.steps.size(); ++k) out.append(line, write_run_log_step(k + 1, log.steps[k], line));
  out.append(kRunLogEnd);
  return out;
}

kernel::Expected<RunLog> parse_run_log(const std::string& text, const std::string& path) {
  RunLog log;
  std::istringstream lines(text);
  std::string line;
  std::size_t number = 0;
  const auto refuse = [&](const std::string& expected) {
    return kernel::Error{path + ": line " + std::to_string(number) + ": " + expected};
  };
  if (!std::getline(lines, line) || (++number, line != kFormatTag)) {
    number = 1;
    return refuse(std::string("expected the format tag `") + kFormatTag + "`");
  }
  bool ended = false;
  while (std::getline(lines, line)) {
    ++number;
    if (ended) return refuse("expected nothing after `end`");
    if (line == "end") {
      ended = true;
      continue;
    }
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) return refuse("expected `key value`");
    const std::string key = line.substr(0, space);
    const std::string value = line.substr(space + 1);
    if (key == "version") {
      log.version = value;
    } else if (key == "input") {
      const std::size_t gap = value.find(' ');
      std::uint64_t hash = 0;
      if (gap == std::string::npos || !parse_hex(value.substr(0, gap), &hash)) {
        return refuse("expected `input <16 hex digits> <path>`");
      }
      log.inputs.emplace_back(value.substr(gap + 1), hash);
    } else if (key == "step") {
      std::istringstream words(value);
      std::size_t k = 0;
      std::string word;
      words >> k;
      if (k != log.steps.size() + 1) {
        return refuse("expected step " + std::to_string(log.steps.size() + 1));
      }
      kernel::StateDigest digest;
      std::size_t field = 0;
      bool total = true;
      while (words >> word) {
        std::uint64_t hash = 0;
        if (!parse_hex(word, &hash) || field >= kernel::kStateFieldCount) {
          return refuse("expected a step number and " + std::to_string(kernel::kStateFieldCount + 1) +
                        " hashes of 16 hex digits");
        }
        if (total) {
          digest.total = hash;
          total = false;
        } else {
          digest.fields[field++] = hash;
        }
      }
      if (field != kernel::kStateFieldCount) {
        return refuse("expected a step number and " + std::to_string(kernel::kStateFieldCount + 1) +
                      " hashes of 16 hex digits");
      }
      log.steps.push_back(digest);
    } else if (!set_run_spec_field(log.spec, key, value)) {
      return refuse("unknown key or malformed value `" + line + "`");
    }
  }
  if (!ended) return refuse("expected the closing `end` line (the log is truncated)");
  if (log.spec.scenario.empty()) return refuse("expected a `scenario` line before `end`");
  return log;
}

}  // namespace imin_app
