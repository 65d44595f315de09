// Method: the one shape of every training method (BC, GAIL, ImIn-GAIL, CFM-RS, CFM-TS and what comes later),
// as Box2D gives every joint the same verbs and TFLite Micro every op one registration. A method is built from a
// MethodSetup by its row of the method-kind table (learner/methods/method_kind.hpp), takes one iteration at a time
// (a TRPO iteration, a BC epoch, one evaluation of a calibration), reports named figures, and keeps its whole state
// in a Checkpoint of named parts; the training runner (learner/training/runner.hpp) resumes, iterates, checks,
// checkpoints, logs and stops every method alike.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/model.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/training/checkpoint.hpp"

namespace learner {

// A number an iteration reports: its name (a train.log key, snake_case), its value and the decimals the progress
// line shows.
struct Figure {
  std::string name;
  double value = 0.0;
  int decimals = 4;
};

// What one iteration did.
struct IterationReport {
  std::uint64_t iteration = 0;  // 1 for the first
  std::vector<Figure> figures;
};

// A trained network and what it is (the policy, ImIn-GAIL's interpolator), with the scale of its output (the
// policy: next speed = action x output_scale m/s; an interpolator: 1).
struct TrainedNetwork {
  std::string role;
  TrainableMlp network;
  double output_scale = 1.0;
};

// What training produced: networks (BC, GAIL, ImIn-GAIL) or a calibrated Krauss parameter set (CFM-RS, CFM-TS),
// with the figures that sum it up (a calibration's best loss, ...).
struct TrainedResult {
  std::vector<TrainedNetwork> networks;  // the first is the policy
  bool krauss = false;
  double max_speed_mps = 0.0, max_accel_mps2 = 0.0, max_decel_mps2 = 0.0, loss = 0.0;  // krauss only
  std::vector<Figure> summary;
};

// A method's own options by name (the flags of its row in the method-kind table without their dashes), every one
// present: the caller fills in the row's defaults for those not given.
struct MethodSettings {
  std::vector<std::pair<std::string, double>> values;
  // The value of `name`; a name the row does not declare is a programming error (hal fatal).
  double number(const std::string& name) const;
  bool flag(const std::string& name) const { return number(name) != 0.0; }
  int integer(const std::string& name) const { return static_cast<int>(number(name)); }
};

// Everything a method is built from.
struct MethodSetup {
  // What it trains on: the scenario with the policy driver (with the expert's cameras when the row asks for
  // them), or with the krauss1998 driver for a calibration. Must outlive the method.
  const kernel::Model* model = nullptr;
  ExpertTrajectories expert;      // the points to imitate: sparse (the paper's setting), dense, or filled
  std::uint64_t seed = 0;         // the training seed
  int iterations = 0;             // the budget, in the row's unit (CFM-TS: tabu moves)
  int threads = 1;                // rollout threads (results are the same for any count)
  double speed_scale_mps = 20.0;  // the policy's action x in (0, 1) times this is the next speed
  const TrainableMlp* start_interpolator = nullptr;  // ImIn-GAIL: InDNet's interpolator starts from it (may be null)
  MethodSettings settings;
};

// The interface.
class Method {
 public:
  virtual ~Method() = default;

  // One iteration: rollouts and updates, an epoch, or one evaluation.
  virtual IterationReport iterate() = 0;
  // Iterations done so far.
  virtual std::uint64_t iterations_done() const = 0;
  // The most iterations this run takes (the budget, or for CFM-TS the evaluations its moves may make).
  virtual std::uint64_t planned_iterations() const = 0;
  // Whether nothing is left to do: the budget is spent, or the method stopped early (a tabu walk at a minimum).
  virtual bool finished() const { return iterations_done() >= planned_iterations(); }

  // The state between iterations as named parts (the runner sets method, seed and iteration), and resuming from
  // it: a part missing or of another shape is refused, naming it.
  virtual Checkpoint checkpoint() const = 0;
  virtual kernel::Expected<void> restore(const Checkpoint& checkpoint) = 0;

  // The policy being trained, or null for a method that calibrates a model instead.
  virtual const TrainableMlp* policy() const = 0;
  // The trained result as it stands.
  virtual TrainedResult result() const = 0;
  // Whether the policy's weights are all finite (the runner stops a diverged training before its checkpoint).
  virtual bool finite() const;
  // A hash of every network's parameters and optimiser state, or of the evaluations so far (16 hex digits when
  // printed); equal hashes mean equal training states.
  virtual std::uint64_t weight_hash() const = 0;

  // What the method found in its inputs, for train.log's header (ImIn-GAIL: the expert's gaps), as key-value
  // pairs, and warnings for the user (empty when none).
  virtual std::vector<std::pair<std::string, std::string>> facts() const { return {}; }
  virtual std::vector<std::string> warnings() const { return {}; }
};

}  // namespace learner
