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

// The remedies of issue 27 both adversarial methods take (adversarial_options.hpp, trpo.hpp); each off by default.
std::vector<MethodOption> adversarial_options() {
  return {{"policy-steps", "TRPO steps per rollout batch, each within the KL bound (DESIGN.md: 1)", Type::integer, 1, 1,
           100, "1"},
          {"gamma", "TRPO's discount (DESIGN.md: 0.99; the paper's released code: 0, a per-state action matcher)",
           Type::number, 0.99, 0.0, 1.0, "0.99"},
          {"update-window",
           "seconds: the paper's released schedule, an update every this many simulated seconds after a first whole "
           "rollout without one (0: one update per whole rollout; the released code: 50)",
           Type::integer, 0, 0, 100000, "0"},
          {"bootstrap-exits",
           "value an exit as the value at the trajectory's last point, not 0 (a fix of the survival bias)", Type::flag,
           0, 0, 1, ""},
          {"observation-matched", "the discriminator's generated class: the points the expert's cameras would see",
           Type::flag, 0, 0, 1, ""},
          {"sighted-rewards", "reward the policy at the points the expert's cameras would see only (0 elsewhere)",
           Type::flag, 0, 0, 1, ""},
          {"logit-reward", "reward log D - log(1 - D) (AIRL's form) instead of -log(1 - D)", Type::flag, 0, 0, 1, ""},
          {"warm-start-epochs", "behavioural-cloning epochs on the expert's points before the first iteration",
           Type::integer, 0, 0, 10000, "0"},
          {"warm-start-lr", "the warm start's Adam learning rate", Type::number, 1e-3, kPositive, kNoLimit, "0.001"}};
}

// GAIL's discriminator schedule and loss.
std::vector<MethodOption> discriminator_options() {
  return {
      {"discriminator-epochs", "GAIL: discriminator epochs per iteration (DESIGN.md: 10; 0 freezes it)", Type::integer,
       10, 0, 1000, "10"},
      {"discriminator-lr", "GAIL: the discriminator's Adam learning rate (DESIGN.md: 1e-3)", Type::number, 1e-3,
       kPositive, kNoLimit, "0.001"},
      {"discriminator-steps", "GAIL: exactly this many discriminator Adam steps per iteration (0: by the epochs)",
       Type::integer, 0, 0, 1000000, "0"},
      {"discriminator-batch", "GAIL: generated samples per discriminator step, each paired with an expert one",
       Type::integer, 32, 1, 1000000, "32"},
      {"discriminator-replay", "GAIL: the discriminator learns from the generated points of this many last rounds",
       Type::integer, 1, 1, 64, "1"},
      {"discriminator-rounds",
       "GAIL: the discriminator learns in the first this-many iterations only, then is frozen (0: every iteration; "
       "the paper's released code: 1, with 500 full-batch steps)",
       Type::integer, 0, 0, 1000000, "0"},
      {"discriminator-freeze", "GAIL: skip the discriminator's round when it starts with both accuracies at least this",
       Type::number, 2.0, 0.5, 1.0, "off"},
      {"discriminator-entropy", "GAIL: minus this times the mean entropy of D in its loss (baselines: 0.001)",
       Type::number, 0.0, 0.0, kNoLimit, "0"},
      {"gradient-penalty", "GAIL: plus this times the mean (|grad D| - 1)^2 at interpolates (DAC: 10)", Type::number,
       0.0, 0.0, kNoLimit, "0"},
      {"wasserstein-critic",
       "GAIL: a WGAN critic instead of the cross-entropy, its score the reward scaled by its running deviation",
       Type::flag, 0, 0, 1, ""}};
}

template <class... Lists>
std::vector<MethodOption> joined(Lists... lists) {
  std::vector<MethodOption> out;
  (out.insert(out.end(), lists.begin(), lists.end()), ...);
  return out;
}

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
                   .options = {{"bc-lr", "bc: the Adam learning rate (DESIGN.md: 1e-3)", Type::number, 1e-3, kPositive,
                                kNoLimit, "0.001"}},
                   .make = make_bc});
  table.push_back(
      {.name = "gail",
       .title = "GAIL",
       .summary = "generative adversarial imitation with TRPO on the expert's points",
       .unit = "iteration",
       .trains = Trains::policy,
       .needs_cameras = true,  // observation matching sees the rollouts as the expert's cameras did
       .two_step = true,
       .default_iterations = 100,
       .budget = ExperimentBudget::adversarial,
       .relative_cost = 3.5e-3,
       .options = joined(std::vector<MethodOption>{kRollouts}, discriminator_options(), adversarial_options()),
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
       .options = joined(
           std::vector<MethodOption>{
               kRollouts,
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
                "0.0001"},
               {"indnet-steps", "imin-gail: exactly this many InDNet Adam steps per iteration (0: by the epochs)",
                Type::integer, 0, 0, 1000000, "0"},
               {"indnet-batch", "imin-gail: generated points per InDNet step", Type::integer, 32, 1, 1000000, "32"},
               {"released-variant",
                "imin-gail: the paper's released ImIn-GAIL instead of InDNet: a reconstruction network and a "
                "discriminator over [x_s, x_e, dt] rows (--indnet-steps, -batch, -rounds and -lr set its schedule)",
                Type::flag, 0, 0, 1, ""},
               {"indnet-rounds",
                "imin-gail: InDNet learns in the first this-many iterations only, then is frozen (0: every "
                "iteration; the paper's released code: 1)",
                Type::integer, 0, 0, 1000000, "0"},
               {"indnet-discriminator-lr",
                "imin-gail: the discriminator module's own Adam learning rate (default: --indnet-lr's)", Type::number,
                -1.0, kPositive, kNoLimit, "indnet-lr"},
               {"symmetric-generated",
                "imin-gail: D's generated class made as the expert's: sighted points, and the gaps between them "
                "re-interpolated from the rollouts' sightings",
                Type::flag, 0, 0, 1, ""}},
           adversarial_options()),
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

std::vector<std::pair<std::string, double>> design_settings(const MethodKind& kind) {
  std::vector<std::pair<std::string, double>> out;
  for (const MethodOption& o : kind.options) {
    if (o.design.has_value() && *o.design != o.fallback) out.emplace_back(o.name, *o.design);
  }
  return out;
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
