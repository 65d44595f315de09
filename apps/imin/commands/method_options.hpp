// The method options of `imin train`: every option of every row of the method-kind table, registered once as a
// flag of the command (learner/methods/method_kind.hpp), and the values a run gives its method: those given on the
// command line, the row's defaults for the rest; an option of another method is refused.
#pragma once

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "learner/methods/method_kind.hpp"

namespace CLI {
class App;
}

namespace imin_app {

// Where the parsed values land, one per option of the table.
struct MethodOptionValues {
  std::vector<learner::MethodOption> options;
  std::deque<double> numbers;  // stable addresses for CLI11
  std::deque<bool> flags;
};

// Registers every option of `table` on `command`; `values` must outlive the parse.
void add_method_options(CLI::App& command, MethodOptionValues& values,
                        const learner::MethodTable& table = learner::builtin_methods());

// The settings of `kind` from what `command` was given; throws "--lambda: an option of imin-gail; --method gail
// takes --rollouts, ..." for a given option that `kind` does not have.
// `preset` gives settings of a protocol where the command line does not (names `kind` lacks are skipped).
learner::MethodSettings method_settings(const CLI::App& command, const MethodOptionValues& values,
                                        const learner::MethodKind& kind,
                                        const std::vector<std::pair<std::string, double>>& preset = {});

// The text train.log records for `value` of `option`: a whole number for an integer or a flag, the shortest
// decimal that reads back the same for a number, the option's default text ("pooled") for a default outside its
// range.
std::string setting_text(const learner::MethodOption& option, double value);

}  // namespace imin_app
