#include "commands/stop_lines_note.hpp"

#include <cstdio>
#include <filesystem>

#include "kernel/spec/cityflow_scenario.hpp"
#include "learner/training/train_log.hpp"

namespace imin_app {

void note_if_stop_lines_differ_from_training(const std::string& model_path, bool policy_stop_lines,
                                             const char* command) {
  const std::string log_path = model_path + ".train.log";
  if (model_path.empty() || !std::filesystem::exists(log_path)) return;
  const auto text = kernel::spec::read_text_file(log_path);
  if (!text.ok()) return;
  const auto log = learner::parse_train_log(text.value(), log_path);
  if (!log.ok()) return;
  for (const auto& [key, value] : log.value().identity) {
    if (key != "policy_stop_lines") continue;
    const bool trained = value == "yes";
    if (trained == policy_stop_lines) return;
    std::fprintf(stderr, "imin %s: note: %s was trained %s --policy-stop-lines (%s); this run is %s it\n", command,
                 model_path.c_str(), trained ? "with" : "without", log_path.c_str(),
                 policy_stop_lines ? "with" : "without");
    return;
  }
}

}  // namespace imin_app
