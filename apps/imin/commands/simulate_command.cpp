#include "commands/simulate_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands/run_options.hpp"
#include "commands/stop_lines_note.hpp"
#include "formats/program_version.hpp"
#include "formats/run_log.hpp"
#include "formats/simulation_outputs.hpp"
#include "formats/trajectory_csv.hpp"
#include "hal/clock.hpp"
#include "hal/fatal.hpp"
#include "hal/file.hpp"
#include "io/interruption.hpp"
#include "io/value_or_throw.hpp"
#include "kernel/canonical_hash.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app {
namespace {

// Writes `text` to `path` atomically, or throws the one-line reason.
void write_output(const std::string& path, const std::string& text) {
  const hal::FileResult result = hal::write_file_atomically(path.c_str(), text.data(), text.size());
  if (!result.ok) throw std::runtime_error(path + ": cannot write: " + result.reason);
}

// Prints a progress bar on stderr while stepping, when stderr is a terminal.
class Progress {
 public:
  explicit Progress(std::int64_t total) : total_(total), enabled_(isatty(2) != 0) {}
  void update(std::int64_t done) {
    if (!enabled_ || total_ <= 0) return;
    const int percent = static_cast<int>(done * 100 / total_);
    if (percent == shown_) return;
    shown_ = percent;
    std::fprintf(stderr, "\r[%-40.*s] %3d%%", percent * 40 / 100, "========================================", percent);
    if (done == total_) std::fputc('\n', stderr);
  }

 private:
  std::int64_t total_;
  bool enabled_;
  int shown_ = -1;
};

}  // namespace

RunOutcome run_steps(const PreparedRun& run, kernel::ObservationSink* sink,
                     const std::function<void(std::int64_t step, const kernel::State& state)>& after_step) {
  kernel::Simulator simulator(run.model);
  if (run.model.driver == kernel::DriverKind::policy) {
    const kernel::Expected<void> set = simulator.set_policy(run.policy);
    IMIN_ASSERT(set.ok(), "prepare_run checked the policy network");
  }
  kernel::State state(run.model);
  const std::int64_t steps = run.model.duration_ms / run.model.interval_ms;
  Progress progress(steps);
  for (std::int64_t k = 0; k < steps; ++k) {
    simulator.step(state, sink);
    if (after_step) after_step(k + 1, state);
    progress.update(k + 1);
  }
  return RunOutcome{kernel::digest_state(state), state.counters()};
}

namespace {

// summary.json: what was run, what it gave (counts, travel time, the state hash) and what it took.
nlohmann::ordered_json summary_json(const RunSpec& spec, const kernel::Model& model, const RunOutcome& outcome,
                                    std::uint64_t wall_ns, std::uint64_t stepping_ns, std::uint64_t output_ns,
                                    bool writer_thread) {
  const kernel::StateCounters& c = outcome.counters;
  nlohmann::ordered_json summary;
  summary["scenario"] = spec.scenario;
  summary["driver"] = spec.driver;
  summary["cityflow_version"] = spec.cityflow_version;
  summary["seed"] = spec.seed;
  summary["vehicles"] = c.entered;
  summary["vehicles_finished"] = c.finished;
  summary["mean_travel_time_s"] =
      c.finished == 0 ? 0.0 : static_cast<double>(c.finished_travel_ms) / 1000.0 / c.finished;
  summary["vehicle_steps"] = c.vehicle_steps;
  summary["sim_seconds"] = static_cast<double>(c.tick * model.interval_ms) / 1000.0;
  summary["wall_seconds"] = static_cast<double>(wall_ns) / 1e9;
  summary["stepping_seconds"] = static_cast<double>(stepping_ns) / 1e9;
  summary["output_seconds"] = static_cast<double>(output_ns) / 1e9;
  summary["writer_thread"] = writer_thread;
  summary["state_hash"] = hex(outcome.digest.total);
  summary["collision_interventions"] = c.collision_interventions;
  return summary;
}

// One `imin simulate`: the run, its files written as it goes and committed together at its end.
void simulate(RunSpec spec, const std::string& out, const std::string& outputs, bool single_thread) {
  const std::uint64_t wall_start = hal::monotonic_ns();
  const OutputSelection selection = parse_outputs(outputs);
  install_interruption_handlers();
  // A config path is recorded absolute, so that `imin replay` finds it from any folder.
  if (spec.scenario.size() > 5 && spec.scenario.ends_with(".json")) {
    spec.scenario = std::filesystem::absolute(spec.scenario).lexically_normal().string();
  }
  if (!spec.model.empty()) spec.model = std::filesystem::absolute(spec.model).lexically_normal().string();
  if (spec.driver == "policy") note_if_stop_lines_differ_from_training(spec.model, spec.policy_stop_lines, "simulate");
  const PreparedRun run = value_or_throw(prepare_run(spec));
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw std::runtime_error(out + ": cannot create the output folder: " + error.message());
  RunLog header;
  header.spec = spec;
  header.version = version_line();
  header.inputs = run.input_hashes;
  // Every file is written as the run goes into a temporary beside it; an error or an interruption before the
  // end removes them all, and the files appear only once the whole run has succeeded.
  const bool writer_thread = !single_thread && std::thread::hardware_concurrency() >= 2;
  SimulationOutputs files(run.model, out, selection, header, writer_thread);
  OutputPoints points(run.model, files);
  // The stepping time is the kernel's (with the points' copy); the output time is what the outputs add to the
  // run: the rest of the loop (the digest, the hand-over or the writing itself, waits for the writer) and the
  // files' completion.
  std::uint64_t stepping_ns = 0;
  std::uint64_t output_ns = 0;
  std::uint64_t mark = hal::monotonic_ns();
  const RunOutcome outcome =
      run_steps(run, files.wants_points() ? &points : nullptr, [&](std::int64_t step, const kernel::State& state) {
        const std::uint64_t stepped = hal::monotonic_ns();
        stepping_ns += stepped - mark;
        files.end_step(static_cast<std::size_t>(step), state);
        stop_if_interrupted("nothing was written");
        mark = hal::monotonic_ns();
        output_ns += mark - stepped;
      });
  if (kernel::Expected<void> finite = kernel::check_finite_speeds(run.model, outcome.counters); !finite.ok()) {
    throw std::runtime_error((spec.model.empty() ? "--driver " + spec.driver : spec.model) + ": " +
                             finite.error().message + "; nothing was written");
  }
  const std::uint64_t committing = hal::monotonic_ns();
  files.commit(out);
  output_ns += hal::monotonic_ns() - committing;
  if (selection.summary) {
    const nlohmann::ordered_json summary =
        summary_json(spec, run.model, outcome, hal::monotonic_ns() - wall_start, stepping_ns, output_ns, writer_thread);
    write_output(out + "/summary.json", summary.dump(2) + "\n");
    std::printf("wrote %s/summary.json (state_hash %s)\n", out.c_str(), hex(outcome.digest.total).c_str());
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto spec = std::make_shared<RunSpec>();
  auto out = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Run a scenario with a driver model; write dense.csv, sparse.csv, summary.json, run.log");
  add_scenario_options(*command, *spec, ScenarioRole::simulated);
  command->add_option("--driver", spec->driver, std::string("Driver model: ") + driver_names())
      ->default_str("cityflow");
  add_duration_option(*command, *spec, "Simulated seconds (default 300 built-in, 3600 from files)");
  add_cameras_option(*command, *spec,
                     "none, signals, points:A,B,... (m) or rate:p (default: ring points, else signals)");
  add_dynamics_option(*command, *spec);
  command->add_option("--substeps", spec->substeps, "Integrator steps per interval (0: automatic)");
  command->add_option("--idm-spread", spec->idm_spread, "Relative spread of per-vehicle IDM parameters");
  command->add_option("--idm-noise", spec->idm_noise_mps2, "IDM acceleration noise, m/s^2");
  command->add_option("--krauss-sigma", spec->krauss_sigma, "Krauss driver imperfection")->default_str("0.5");
  command->add_flag("!--no-signal-plan", spec->signal_plan, "Use the roadnet's fixed phase times");
  command->add_option("--max-vehicles", spec->max_vehicles, "Refuse scenarios creating more vehicles");
  command->add_option(
      "--model", spec->model,
      "The policy's .imn model (--driver policy), or a Krauss parameter file (--driver krauss1998|krauss)");
  command->add_flag("--policy-sample", spec->policy_sample, "Sample the policy's Beta head instead of its mean");
  command->add_option("--out", *out, "Output folder")->required();
  auto outputs = std::make_shared<std::string>("dense,sparse,summary,log");
  command
      ->add_option("--outputs", *outputs,
                   "The files to write, a comma-separated list of dense, sparse, summary, log (a user who needs "
                   "counts pays for counts)")
      ->default_str("dense,sparse,summary,log");
  auto single_thread = std::make_shared<bool>(false);
  command->add_flag("--single-thread", *single_thread,
                    "Format and write the outputs on the stepping thread (default: on a writer thread of their own "
                    "when the machine has two cores or more; the files are the same)");
  command->callback([spec, out, outputs, single_thread] { simulate(*spec, *out, *outputs, *single_thread); });
}

void add_replay_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto despite_inputs = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "replay", "Re-run a recorded run.log and report 'identical' or the first differing step and field");
  command->add_option("run_log", *path, "The run.log of an earlier `imin simulate`")->required();
  command->add_flag("--despite-changed-inputs", *despite_inputs,
                    "When an input file changed since the recording, say so and replay anyway, to find the first "
                    "step and field the change acts on");
  command->callback([path, despite_inputs] {
    const RunLog recorded = value_or_throw(parse_run_log(value_or_throw(kernel::spec::read_text_file(*path)), *path));
    const PreparedRun prepared = value_or_throw(prepare_run(recorded.spec));
    for (const auto& [input, hash] : recorded.inputs) {
      for (const auto& [now_path, now_hash] : prepared.input_hashes) {
        if (now_path == input && now_hash != hash) {
          std::printf("%s: input %s changed (recorded %s, now %s)\n", *despite_inputs ? "note" : "differs",
                      input.c_str(), hex(hash).c_str(), hex(now_hash).c_str());
          if (!*despite_inputs) throw CLI::RuntimeError(1);
        }
      }
    }
    std::vector<kernel::StateDigest> now;
    kernel::StateDigester digester(prepared.model.spawns.size());
    run_steps(prepared, nullptr,
              [&](std::int64_t, const kernel::State& state) { now.push_back(digester.digest(state)); });
    const std::size_t common = std::min(now.size(), recorded.steps.size());
    for (std::size_t k = 0; k < common; ++k) {
      if (now[k].total == recorded.steps[k].total && now[k].fields == recorded.steps[k].fields) continue;
      for (std::size_t f = 0; f < kernel::kStateFieldCount; ++f) {
        if (now[k].fields[f] == recorded.steps[k].fields[f]) continue;
        std::printf("differs: step %zu, field %s (recorded %s, now %s)\n", k + 1,
                    kernel::state_field_name(static_cast<kernel::StateField>(f)),
                    hex(recorded.steps[k].fields[f]).c_str(), hex(now[k].fields[f]).c_str());
        throw CLI::RuntimeError(1);
      }
      std::printf("differs: step %zu, state hash (recorded %s, now %s)\n", k + 1, hex(recorded.steps[k].total).c_str(),
                  hex(now[k].total).c_str());
      throw CLI::RuntimeError(1);
    }
    if (now.size() != recorded.steps.size()) {
      std::printf("differs: the log records %zu steps, the run has %zu\n", recorded.steps.size(), now.size());
      throw CLI::RuntimeError(1);
    }
    std::printf("identical: %zu steps, state_hash %s\n", now.size(), now.empty() ? "-" : hex(now.back().total).c_str());
  });
}

}  // namespace imin_app
