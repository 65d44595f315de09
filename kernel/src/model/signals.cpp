// Traffic lights: their phases and which road links each opens, and the signal plan's phase of every second.
#include "model/builder.hpp"

namespace kernel::model_build {

std::optional<Error> Builder::build_signals() {
  std::vector<std::uint32_t> signal_of(network_.intersections.size(), kNone);
  for (std::uint32_t i = 0; i < network_.intersections.size(); ++i) {
    const spec::IntersectionSpec& node = network_.intersections[i];
    if (node.is_virtual || node.phases.empty()) continue;
    Signal signal;
    signal.intersection = i;
    signal.first_phase = static_cast<std::uint32_t>(model_.phases.size());
    signal.phase_count = static_cast<std::uint32_t>(node.phases.size());
    signal.road_link_count = static_cast<std::uint32_t>(node.road_links.size());
    signal.first_green = static_cast<std::uint32_t>(model_.phase_green.size());
    for (const spec::PhaseSpec& phase : node.phases) {
      model_.phases.push_back({phase.duration_ms});
      const std::size_t row = model_.phase_green.size();
      model_.phase_green.resize(row + node.road_links.size(), 0);
      for (const std::uint32_t green : phase.green_road_links) model_.phase_green[row + green] = 1;
    }
    signal_of[i] = static_cast<std::uint32_t>(model_.signals.size());
    model_.signals.push_back(signal);
    model_.signal_ids.push_back(node.id);
  }
  for (std::uint32_t i = 0; i < network_.intersections.size(); ++i) {
    for (const std::uint32_t d : intersection_links_[i]) model_.drivables[d].signal = signal_of[i];
  }
  if (options_.use_signal_plan && scenario_.signal_plan) {
    const spec::SignalPlanSpec& plan = *scenario_.signal_plan;
    for (std::uint32_t column = 0; column < plan.intersections.size(); ++column) {
      const std::uint32_t s = signal_of[plan.intersections[column]];
      if (s == kNone) {
        return Error{scenario_.signal_plan_path + ": column " + std::to_string(column + 1) + " (" +
                     network_.intersections[plan.intersections[column]].id +
                     "): this intersection has no traffic light; expected a signalised intersection"};
      }
      model_.signals[s].plan_column = column;
      for (std::size_t row = 0; row < plan.phase_by_second.size(); ++row) {
        if (plan.phase_by_second[row][column] >= model_.signals[s].phase_count) {
          return Error{scenario_.signal_plan_path + ": row " + std::to_string(row + 2) + ", column " +
                       std::to_string(column + 1) + ": phase " + std::to_string(plan.phase_by_second[row][column]) +
                       " of " + model_.signal_ids[s] + "; expected a phase index below " +
                       std::to_string(model_.signals[s].phase_count)};
        }
      }
    }
    model_.plan_phase_by_second = plan.phase_by_second;
  }
  return std::nullopt;
}

}  // namespace kernel::model_build
