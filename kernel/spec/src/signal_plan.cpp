// Signal-plan TSV -> SignalPlanSpec, cell by cell with row and column in every message.
#include "kernel/spec/signal_plan.hpp"

#include <charconv>
#include <string>

#include "id_index.hpp"

namespace kernel::spec {
namespace {

// Splits `line` at tabs (a trailing carriage return from a Windows editor is dropped).
std::vector<std::string_view> split_cells(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    cells.push_back(line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
    if (tab == std::string_view::npos) return cells;
    start = tab + 1;
  }
}

std::string trimmed(std::string_view cell) {
  while (!cell.empty() && (cell.front() == ' ')) cell.remove_prefix(1);
  while (!cell.empty() && (cell.back() == ' ')) cell.remove_suffix(1);
  return std::string(cell);
}

}  // namespace

Expected<SignalPlanSpec> load_signal_plan(std::string_view text, std::string_view file, const NetworkSpec& network) {
  const auto error_at = [file](std::size_t row, std::size_t column, const std::string& reason) {
    return Error{std::string(file) + ": row " + std::to_string(row) + ", column " + std::to_string(column) +
                     ": " + reason};
  };
  SignalPlanSpec plan;
  const IdIndex intersection_index = index_intersection_ids(network);
  std::size_t row = 0;
  std::size_t line_start = 0;
  while (line_start < text.size()) {
    const std::size_t line_end = std::min(text.find('\n', line_start), text.size());
    const std::string_view line = text.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    ++row;
    if (line.empty() || line == "\r") {
      if (row == 1) return error_at(1, 1, "expected a header of intersection ids, got an empty line");
      continue;  // blank lines (a final newline, say) carry no second
    }
    const std::vector<std::string_view> cells = split_cells(line);
    if (row == 1) {
      for (std::size_t column = 0; column < cells.size(); ++column) {
        const std::string id = trimmed(cells[column]);
        const std::optional<std::uint32_t> index = intersection_index.find(id);
        if (!index) return error_at(row, column + 1, "unknown intersection id '" + id + "'");
        const std::uint32_t found = *index;
        if (network.intersections[found].is_virtual) {
          return error_at(row, column + 1, "intersection '" + id + "' is virtual and has no signal");
        }
        for (std::uint32_t earlier : plan.intersections) {
          if (earlier == found) return error_at(row, column + 1, "intersection '" + id + "' is listed twice");
        }
        plan.intersections.push_back(found);
      }
      continue;
    }
    if (cells.size() != plan.intersections.size()) {
      return error_at(row, std::min(cells.size(), plan.intersections.size()) + 1,
                      "expected " + std::to_string(plan.intersections.size()) + " tab-separated cells, got " +
                          std::to_string(cells.size()));
    }
    std::vector<std::uint32_t> phases;
    phases.reserve(cells.size());
    for (std::size_t column = 0; column < cells.size(); ++column) {
      const std::string cell = trimmed(cells[column]);
      if (cell.empty()) return error_at(row, column + 1, "expected a phase index, got an empty cell");
      std::uint32_t phase = 0;
      const auto [end, status] = std::from_chars(cell.data(), cell.data() + cell.size(), phase);
      if (status != std::errc() || end != cell.data() + cell.size()) {
        return error_at(row, column + 1, "expected a phase index (a whole number >= 0), got '" + cell + "'");
      }
      const IntersectionSpec& intersection = network.intersections[plan.intersections[column]];
      if (phase >= intersection.phases.size()) {
        return error_at(row, column + 1,
                        "phase " + cell + " does not exist: intersection '" + intersection.id + "' has " +
                            std::to_string(intersection.phases.size()) + " phases");
      }
      phases.push_back(phase);
    }
    plan.phase_by_second.push_back(std::move(phases));
  }
  if (plan.intersections.empty()) return error_at(1, 1, "expected a header of intersection ids, got an empty file");
  return plan;
}

}  // namespace kernel::spec
