// The method-kind table: one row per training method, which `imin train --method` (its help and validation), the
// experiment's plan, tables and figures, and the checkpoint's method tag all read. Adding a method is one file
// (learner/src/methods/<name>.cpp: the class and its factory) plus one row in method_kinds.cpp; a test may build a
// table of its own with one more row (tests/learner/methods/method_kind_test.cpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learner/methods/method.hpp"

namespace learner {

// What a method trains, and so what its output file is.
enum class Trains {
  policy,  // a policy network (an .imn, run by the policy driver)
  krauss,  // a calibrated Krauss driver (a Krauss parameter file, run by the krauss1998 driver)
};

// Which budget of `imin experiment` sets a method's iterations (experiment_plan.hpp's Budget).
enum class ExperimentBudget { adversarial, bc_epochs, random_draws, tabu_moves };

// One option of a method, a flag of `imin train` without its dashes: a number (an integer when `integer`), or an
// on/off flag; `low`..`high` is the range a given value must lie in, `fallback` the paper's default (it may lie
// outside the range to mean "not given", as "pooled" for observed-share), `fallback_text` its help text.
struct MethodOption {
  std::string name;
  std::string help;
  enum class Type { number, integer, flag } type = Type::number;
  double fallback = 0.0;
  double low = 0.0, high = 0.0;
  std::string fallback_text;
  std::optional<double> design = std::nullopt;  // DESIGN.md's value when the default differs from it
};

// Options whose default was tuned away from DESIGN.md's (issue 27) keep DESIGN.md's value (the paper's, for
// ImIn-GAIL) as `design`, so that the experiment can run that row too.
struct MethodKind {
  std::string name;     // --method, the checkpoint's tag, the experiment's run keys: "imin-gail"
  std::string title;    // the tables' and figures' name: "ImIn-GAIL"
  std::string summary;  // one line for --method's help
  std::string unit;     // what one iteration is: "iteration", "epoch", "evaluation"
  Trains trains = Trains::policy;
  bool needs_cameras = false;             // the method downsamples its rollouts by the cameras that observed the expert
  bool two_step = false;                  // --two-step may fill the expert's gaps before training
  bool starts_from_interpolator = false;  // --interpolator gives the method a trained interpolator to start from
  int default_iterations = 100;           // imin train without --iterations (the paper's setting)
  ExperimentBudget budget = ExperimentBudget::adversarial;
  double relative_cost = 1e-4;  // seconds per expert point of a run of the experiment's budget, roughly
  std::vector<MethodOption> options = {};
  std::string design_title = "";  // the tables' name of the row with DESIGN.md's settings: "GAIL, DESIGN settings"
  // Builds the method; refuses inputs it cannot train on (an interpolator of another shape, ...).
  kernel::Expected<std::unique_ptr<Method>> (*make)(const MethodSetup& setup) = nullptr;
};

// A table of method kinds, in the order of the paper's Table 2 rows.
using MethodTable = std::vector<MethodKind>;

// The built-in methods: cfm-rs, cfm-ts, bc, gail, imin-gail.
const MethodTable& builtin_methods();

// The row named `name` in `table`, or null.
const MethodKind* find_method(const std::string& name, const MethodTable& table = builtin_methods());

// The names of `table` joined for a message: "cfm-rs, cfm-ts, bc, gail or imin-gail".
std::string method_names(const MethodTable& table = builtin_methods(), const std::string& last_joiner = " or ");

// The options of every row of `table`, each once by name (a shared option keeps the first row's text).
std::vector<MethodOption> all_method_options(const MethodTable& table = builtin_methods());

// `kind`'s settings: the value given for each of its options (by name, from `given`), else the option's default.
MethodSettings settings_for(const MethodKind& kind, const std::vector<std::pair<std::string, double>>& given);

// Whether `kind` declares the option `name`.
bool has_option(const MethodKind& kind, const std::string& name);

// The options of `kind` whose default differs from DESIGN.md's value, with that value (empty: the defaults are
// DESIGN.md's).
std::vector<std::pair<std::string, double>> design_settings(const MethodKind& kind);

}  // namespace learner
