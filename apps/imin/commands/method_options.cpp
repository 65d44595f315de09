#include "commands/method_options.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <stdexcept>

#include "formats/shortest_decimal.hpp"

namespace imin_app {
namespace {

using Type = learner::MethodOption::Type;

// The rows that declare option `name`, for the refusal.
std::string owners(const std::string& name, const learner::MethodTable& table) {
  std::string out;
  for (const learner::MethodKind& kind : table) {
    if (learner::has_option(kind, name)) out += (out.empty() ? "" : ", ") + kind.name;
  }
  return out;
}

}  // namespace

void add_method_options(CLI::App& command, MethodOptionValues& values, const learner::MethodTable& table) {
  values.options = learner::all_method_options(table);
  for (const learner::MethodOption& o : values.options) {
    values.numbers.push_back(o.fallback);
    values.flags.push_back(false);
    const std::string flag = "--" + o.name;
    if (o.type == Type::flag) {
      command.add_flag(flag, values.flags.back(), o.help);
      continue;
    }
    CLI::Option* option = command.add_option(flag, values.numbers.back(), o.help)->default_str(o.fallback_text);
    option->check(CLI::Range(o.low, o.high));
    if (o.type == Type::integer) {
      option->check(CLI::Validator(
          [](std::string& text) {
            const double v = std::strtod(text.c_str(), nullptr);
            return v == std::floor(v) ? std::string() : "expected a whole number, not " + text;
          },
          "INTEGER"));
    }
  }
}

learner::MethodSettings method_settings(const CLI::App& command, const MethodOptionValues& values,
                                        const learner::MethodKind& kind,
                                        const std::vector<std::pair<std::string, double>>& preset) {
  std::vector<std::pair<std::string, double>> given;
  for (const auto& [name, value] : preset) {
    if (learner::has_option(kind, name) && command.count("--" + name) == 0) given.emplace_back(name, value);
  }
  for (std::size_t k = 0; k < values.options.size(); ++k) {
    const learner::MethodOption& o = values.options[k];
    if (command.count("--" + o.name) == 0) continue;
    if (!learner::has_option(kind, o.name)) {
      std::string takes;
      for (const learner::MethodOption& own : kind.options) takes += (takes.empty() ? " --" : ", --") + own.name;
      throw std::runtime_error("--" + o.name + ": an option of " + owners(o.name, learner::builtin_methods()) +
                               "; --method " + kind.name + " takes " + (takes.empty() ? " none" : takes));
    }
    given.emplace_back(o.name, o.type == Type::flag ? (values.flags[k] ? 1.0 : 0.0) : values.numbers[k]);
  }
  return learner::settings_for(kind, given);
}

std::string setting_text(const learner::MethodOption& option, double value) {
  if (option.type != Type::number) return std::to_string(static_cast<long long>(value));
  if (value == option.fallback && !(option.low <= value && value <= option.high)) return option.fallback_text;
  char text[32];
  *write_shortest_decimal(value, text) = '\0';
  return text;
}

}  // namespace imin_app
