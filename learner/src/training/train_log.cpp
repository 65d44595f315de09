#include "learner/training/train_log.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace learner {
namespace {

constexpr const char* kFormatTag = "imin-train-log 1";

// `value` printed so that strtod reads back the same double.
std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

bool parse_u64(const std::string& text, std::uint64_t* value) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), *value);
  return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size();
}

bool parse_double(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

void figures_line(std::string& out, const std::string& head, const std::vector<std::pair<std::string, double>>& f) {
  out += head;
  for (const auto& [name, value] : f) out += " " + name + " " + exact(value);
  out += "\n";
}

}  // namespace

TrainLogRecord record_of(const IterationReport& report) {
  TrainLogRecord r;
  r.iteration = report.iteration;
  for (const Figure& f : report.figures) r.figures.emplace_back(f.name, f.value);
  return r;
}

std::string format_train_log(const TrainLog& log) {
  std::string out = std::string(kFormatTag) + "\n";
  for (const auto& [key, value] : log.identity) out += key + " " + value + "\n";
  out += "iterations " + std::to_string(log.iterations) + "\nthreads " + std::to_string(log.threads) + "\n";
  for (const auto& [key, value] : log.facts) out += "fact " + key + " " + value + "\n";
  std::size_t resumed = 0;
  for (std::size_t k = 0; k <= log.records.size(); ++k) {
    const std::uint64_t done = k == 0 ? 0 : log.records[k - 1].iteration;
    while (resumed < log.resumed_after.size() && log.resumed_after[resumed] <= done) {
      out += "resumed " + std::to_string(log.resumed_after[resumed++]) + "\n";
    }
    if (k < log.records.size()) {
      figures_line(out, log.unit + " " + std::to_string(log.records[k].iteration), log.records[k].figures);
    }
  }
  for (; resumed < log.resumed_after.size(); ++resumed)
    out += "resumed " + std::to_string(log.resumed_after[resumed]) + "\n";
  if (!log.result.empty()) figures_line(out, "result", log.result);
  return out;
}

kernel::Expected<TrainLog> parse_train_log(const std::string& text, const std::string& path) {
  TrainLog log;
  std::vector<std::string> lines;
  for (std::istringstream in(text); lines.emplace_back(), std::getline(in, lines.back());) {
  }
  lines.pop_back();
  std::size_t number = 1;  // the number of the line being read (from 1), for messages
  const auto refuse = [&](const std::string& expected) {
    return kernel::Error{path + ": line " + std::to_string(number) + ": " + expected};
  };
  if (lines.empty() || lines[0] != kFormatTag)
    return refuse(std::string("expected the format tag `") + kFormatTag + "`");
  bool budget = false, threads = false;
  // Reads "name value name value ..." after the first two words of `words`.
  const auto figures = [&](std::istringstream& words, std::vector<std::pair<std::string, double>>* out) {
    std::string name, value;
    while (words >> name) {
      double v = 0.0;
      if (!(words >> value) || !parse_double(value, &v)) return false;
      out->emplace_back(name, v);
    }
    return true;
  };
  for (std::size_t at = 1; at < lines.size(); ++at) {
    number = at + 1;
    const std::string& line = lines[at];
    const std::size_t space = line.find(' ');
    if (space == std::string::npos || space == 0) return refuse("expected `key value`");
    const std::string key = line.substr(0, space);
    const std::string value = line.substr(space + 1);
    std::istringstream words(value);
    std::uint64_t n = 0;
    if (key == "iterations" || key == "threads") {
      if (!parse_u64(value, &n) || n == 0 || n > 1000000) return refuse("expected `" + key + " <1 to 1000000>`");
      (key == "iterations" ? log.iterations : log.threads) = static_cast<int>(n);
      (key == "iterations" ? budget : threads) = true;
    } else if (key == "fact") {
      const std::size_t gap = value.find(' ');
      if (gap == std::string::npos || gap == 0) return refuse("expected `fact <key> <value>`");
      log.facts.emplace_back(value.substr(0, gap), value.substr(gap + 1));
    } else if (key == "resumed") {
      if (!parse_u64(value, &n)) return refuse("expected `resumed <iteration>`");
      log.resumed_after.push_back(n);
    } else if (key == "result") {
      if (!figures(words, &log.result)) return refuse("expected `result <name> <number> ...`");
    } else if (budget && threads) {
      // After the budget come the records: "<unit> <k> <name> <value> ...".
      std::string k;
      TrainLogRecord record;
      words >> k;
      if (!parse_u64(k, &record.iteration) || !figures(words, &record.figures)) {
        return refuse("expected `<unit> <iteration> <name> <number> ...`");
      }
      if (record.iteration != (log.records.empty() ? 1 : log.records.back().iteration + 1)) {
        return refuse("expected " + key + " " +
                      std::to_string(log.records.empty() ? 1 : log.records.back().iteration + 1));
      }
      if (!log.records.empty() && key != log.unit) return refuse("expected `" + log.unit + " ...`, the records' unit");
      log.unit = key;
      log.records.push_back(std::move(record));
    } else {
      log.identity.emplace_back(key, value);
    }
  }
  if (!budget || !threads) return refuse("expected the `iterations` and `threads` lines (the log is truncated)");
  return log;
}

bool same_training(const TrainLog& a, const TrainLog& b) { return a.identity == b.identity; }

}  // namespace learner
