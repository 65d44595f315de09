// The built-in rows of the method-kind table, in the order of the paper's Table 2, and the table's lookups.
#include <limits>

#include "learner/methods/method_kind.hpp"

namespace learner {

// Each method's factory, defined in its own file.
kernel::Expected<std::unique_ptr<Method>> make_cfm_rs(const MethodSetup& setup);
kernel::Expected<std::unique_ptr<Method>> make_cfm_ts(const MethodSetup& setup);
kernel::Expected<std::unique_ptr<Method>> make_bc(const MethodSetup& setup);
kernel::Expected<std::unique_ptr<Method>> make_gail(const MethodSetup& setup);
kernel::Expected<std::unique_ptr<Method>> make_imin_gail(const MethodSetup& setup);

namespace {

using Type = MethodOption::Type;
constexpr double kNoLimit = std::numeric_limits<double>::infinity();
constexpr double kPositive = std::numeric_limits<double>::min();

const MethodOption kRollouts = {"rollouts", "Rollouts per iteration", Type::integer, 1, 1, 1024, "1"};

MethodTable make_builtin_methods() {
  MethodTable table;
  table.push_back({.name = "cfm-rs",
                   .title = "CFM-RS",
                   .summary = "calibrate the Krauss model's max speed, accel and decel by random search",
                   .unit = "evaluation",
                   .trains = Trains::krauss,
                   .two_step = true,
                   .default_iterations = 100,
                   .budget = ExperimentBudget::random_draws,
                   .relative_cost = 1e-4,
                   .make = make_cfm_rs});
  table.push_back({.name = "cfm-ts",
                   .title = "CFM-TS",
                   .summary = "calibrate the same by the paper's tabu search on a 0.05 grid (--iterations: moves)",
                   .unit = "evaluation",
                   .trains = Trains::krauss,
                   .two_step = true,
                   .default_iterations = 30,
                   .budget = ExperimentBudget::tabu_moves,
                   .relative_cost = 1e-4,
                   .make = make_cfm_ts});
  table.push_back({.name = "bc",
                   .title = "BC",
                   .summary = "behavioural cloning: regress the expert's next speed on its state (Beta likelihood)",
                   .unit = "epoch",
                   .trains = Trains::policy,
                   .two_step = true,
                   .default_iterations = 100,
                   .budget = ExperimentBudget::bc_epochs,
                   .relative_cost = 1e-4,
                   .make = make_bc});
  table.push_back({.name = "gail",
                   .title = "GAIL",
                   .summary = "generative adversarial imitation with TRPO on the expert's points",
                   .unit = "iteration",
                   .trains = Trains::policy,
                   .two_step = true,
                   .default_iterations = 100,
                   .budget = ExperimentBudget::adversarial,
                   .relative_cost = 3.5e-3,
                   .options = {kRollouts,
                               {"discriminator-epochs",
                                "GAIL: discriminator epochs per iteration (DESIGN.md: 10; 0 "
                                "freezes it)",
                                Type::integer, 10, 0, 1000, "10"},
                               {"discriminator-lr", "GAIL: the discriminator's Adam learning rate (DESIGN.md: 1e-3)",
                                Type::number, 1e-3, kPositive, kNoLimit, "0.001"}},
                   .make = make_gail});
  table.push_back(
      {.name = "imin-gail",
       .title = "ImIn-GAIL",
       .summary = "the paper's method: GAIL with the interpolator-discriminator network (InDNet)",
       .unit = "iteration",
       .trains = Trains::policy,
       .needs_cameras = true,
       .starts_from_interpolator = true,
       .default_iterations = 100,
       .budget = ExperimentBudget::adversarial,
       .relative_cost = 5e-3,
       .options = {kRollouts,
                   {"lambda", "imin-gail: the weight of L_INT in InDNet's loss", Type::number, 0.5, 0.0, 1.0, "0.5"},
                   {"gap-input", "imin-gail: give the interpolator t_e - t_s too", Type::flag, 0, 0, 1, ""},
                   {"no-observed-expert",
                    "imin-gail: keep the observed sparse points out of the expert class (interpolated points only)",
                    Type::flag, 0, 0, 1, ""},
                   {"observed-share",
                    "imin-gail: the share of each expert minibatch taken from the observed points (default: pooled "
                    "with the interpolated ones, in proportion to their counts)",
                    Type::number, -1.0, 0.0, 1.0, "pooled"},
                   {"stop-discrimination-gradient",
                    "imin-gail: L_D does not train the interpolator (the ablation of the paper's joint training)",
                    Type::flag, 0, 0, 1, ""},
                   {"indnet-epochs", "imin-gail: InDNet epochs per iteration", Type::integer, 10, 0, 1000, "10"},
                   {"indnet-lr", "imin-gail: InDNet's Adam learning rate", Type::number, 1e-4, kPositive, kNoLimit,
                    "0.0001"}},
       .make = make_imin_gail});
  return table;
}

}  // namespace

const MethodTable& builtin_methods() {
  static const MethodTable table = make_builtin_methods();
  return table;
}

const MethodKind* find_method(const std::string& name, const MethodTable& table) {
  for (const MethodKind& kind : table) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

std::string method_names(const MethodTable& table, const std::string& last_joiner) {
  std::string out;
  for (std::size_t k = 0; k < table.size(); ++k) {
    out += (k == 0 ? "" : k + 1 == table.size() ? last_joiner : ", ") + table[k].name;
  }
  return out;
}

std::vector<MethodOption> all_method_options(const MethodTable& table) {
  std::vector<MethodOption> out;
  for (const MethodKind& kind : table) {
    for (const MethodOption& option : kind.options) {
      bool seen = false;
      for (const MethodOption& o : out) seen = seen || o.name == option.name;
      if (!seen) out.push_back(option);
    }
  }
  return out;
}

bool has_option(const MethodKind& kind, const std::string& name) {
  for (const MethodOption& o : kind.options) {
    if (o.name == name) return true;
  }
  return false;
}

MethodSettings settings_for(const MethodKind& kind, const std::vector<std::pair<std::string, double>>& given) {
  MethodSettings settings;
  for (const MethodOption& option : kind.options) {
    double value = option.fallback;
    for (const auto& [name, v] : given) {
      if (name == option.name) value = v;
    }
    settings.values.emplace_back(option.name, value);
  }
  return settings;
}

}  // namespace learner
