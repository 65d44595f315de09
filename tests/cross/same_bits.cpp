// The same bits on every machine (docs/DETERMINISM.md): prints one line per run, `<run> <16 hex digits>`, for the
// kernel's golden runs (the ring's noisy IDM expert, with ideal and lagged dynamics; the intersection; Hangzhou
// 4x4's hour under CityFlow's current and 2019 rules; a ring driven by a float32 and by an int16 policy, both
// sampling their Beta heads), then the policy's and the whole trained state's hash after each iteration of a short
// GAIL run (so a difference names the iteration it starts in) and the hash of its int16 export: 12 lines.
// tests/cross/check_same_bits.cmake runs it on x86-64, under glibc's non-FMA paths, and built for aarch64 under
// qemu-aarch64, and requires the same list from each. No GoogleTest: it must build with a cross compiler alone.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "kernel/canonical_hash.hpp"
#include "kernel/model_builder.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "kernel/state_hash.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/export/quantization_check.hpp"
#include "learner/methods/method_kind.hpp"
#include "learner/nets/float_mlp.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "nn/model_file.hpp"

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "same_bits: %s\n", what.c_str());
  std::exit(1);
}

template <class T>
T take(kernel::Expected<T> e, const std::string& what) {
  if (!e.ok()) fail(what + ": " + e.error().message);
  return std::move(e).value();
}

void check(const kernel::Expected<void>& e, const std::string& what) {
  if (!e.ok()) fail(what + ": " + e.error().message);
}

void print(const char* name, std::uint64_t hash) {
  char hex[17];
  kernel::format_hash_hex(hash, hex);
  std::printf("%s %s\n", name, hex);
  std::fflush(stdout);
}

kernel::Model model_of(const std::string& scenario, kernel::ModelOptions options) {
  return take(kernel::build_model(take(kernel::spec::load_scenario(scenario), scenario), options), scenario);
}

kernel::ModelOptions options_for(kernel::DriverKind driver, double seconds) {
  kernel::ModelOptions options;
  options.driver = driver;
  options.duration_ms = static_cast<std::int64_t>(seconds * 1000.0);
  return options;
}

// The ring's camera preset and its noisy, spread IDM expert (the main job's).
kernel::ModelOptions ring_expert_options(double seconds) {
  kernel::ModelOptions options = options_for(kernel::DriverKind::idm, seconds);
  options.seed = 1;
  options.cameras = take(kernel::parse_camera_options("points:0,57.5,115,172.5"), "cameras");
  options.idm_spread = 0.1;
  options.idm_accel_noise_mps2 = 0.3;
  return options;
}

// Steps `model` to its end (or `steps`) and returns the state hash; `sink` sees every point.
std::uint64_t run(const kernel::Model& model, std::int64_t steps, kernel::ObservationSink* sink = nullptr,
                  const kernel::PolicyInput* policy = nullptr) {
  kernel::Simulator simulator(model);
  if (policy != nullptr) check(simulator.set_policy(*policy), "policy");
  kernel::State state(model);
  for (std::int64_t k = 0; k < steps; ++k) simulator.step(state, sink);
  return kernel::digest_state(state).total;
}

// A policy's .imn bytes read back by nn/ (its layers point into `storage`).
struct PolicyFile {
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint32_t> storage;
  nn::Model model;
};

template <class Mlp>
void read_policy(const Mlp& mlp, PolicyFile* file) {
  file->bytes.resize(nn::model_file_bytes(mlp));
  nn::write_model(mlp, 20.0f, file->bytes.data(), file->bytes.size());
  file->storage.resize(file->bytes.size() / 4 + 1);
  nn::ModelError error;
  if (!nn::read_model(file->bytes.data(), file->bytes.size(), file->storage.data(), file->storage.size() * 4,
                      &file->model, &error)) {
    fail(std::string("policy: ") + error.message);
  }
}

// The expert's sightings, vehicle by vehicle in time order, as the learner reads them.
learner::ExpertTrajectories ring_sightings(int seconds) {
  struct Sink final : kernel::ObservationSink {
    const kernel::Model& model;
    learner::ExpertTrajectories* out;
    Sink(const kernel::Model& m, learner::ExpertTrajectories* o) : model(m), out(o) {}
    void on_point(const kernel::DensePoint& p) override {
      if (!p.sighted) return;
      learner::ExpertPoint e{p.ordinal,   p.time_ms,        p.drivable, p.route_m,
                             p.speed_mps, p.next_speed_mps, {},         p.position_m};
      kernel::observation_features(model, p, e.features);
      out->points.push_back(e);
    }
    void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  };
  const kernel::Model model = model_of("ring", ring_expert_options(seconds));
  learner::ExpertTrajectories sightings;
  Sink sink(model, &sightings);
  run(model, seconds, &sink);
  std::stable_sort(sightings.points.begin(), sightings.points.end(), [](const auto& a, const auto& b) {
    return a.ordinal != b.ordinal ? a.ordinal < b.ordinal : a.time_ms < b.time_ms;
  });
  return sightings;
}

void kernel_runs() {
  print("ring_idm_noisy_300s", run(model_of("ring", ring_expert_options(300)), 300));
  kernel::ModelOptions lagged = ring_expert_options(300);
  lagged.dynamics = kernel::DynamicsMode::lagged;
  print("ring_idm_noisy_lagged_300s", run(model_of("ring", lagged), 300));
  print("intersection_cityflow_600s",
        run(model_of("intersection", options_for(kernel::DriverKind::cityflow, 600)), 600));
  for (const auto& [name, version] : {std::pair{"hangzhou_4x4_current_3600s", kernel::CityflowVersion::current},
                                      std::pair{"hangzhou_4x4_2019_3600s", kernel::CityflowVersion::v2019}}) {
    kernel::ModelOptions options = options_for(kernel::DriverKind::cityflow, 3600);
    options.cityflow_version = version;
    print(name, run(model_of("hangzhou_4x4", options), 3600));
  }
}

void policy_runs() {
  learner::FloatMlp policy = learner::initial_mlp({kernel::kFeatureCount, 32, 32, 2}, nn::Activation::tanh, 9, 1);
  policy.biases[2] = {1.0f, 0.5f};  // a Beta mean above one half: the vehicles drive
  const kernel::Model model = model_of("ring", options_for(kernel::DriverKind::policy, 300));
  PolicyFile f32;
  read_policy(policy.mlp(), &f32);
  const kernel::PolicyInput sampled_f32{f32.model, true, 5};
  print("ring_policy_f32_sampled_300s", run(model, 300, nullptr, &sampled_f32));
  PolicyFile q16;
  const learner::QuantizedMlp quantized = take(learner::quantize_over_its_box(policy.mlp()), "quantize");
  read_policy(quantized.mlp(), &q16);
  const kernel::PolicyInput sampled_q16{q16.model, true, 5};
  print("ring_policy_q16_sampled_300s", run(model, 300, nullptr, &sampled_q16));
}

void gail_run() {
  constexpr int kSeconds = 30;
  kernel::ModelOptions options = options_for(kernel::DriverKind::policy, kSeconds);
  options.cameras = take(kernel::parse_camera_options("points:0,57.5,115,172.5"), "cameras");
  const kernel::Model model = model_of("ring", options);
  const learner::MethodKind& kind = *learner::find_method("gail");
  learner::MethodSetup setup;
  setup.model = &model;
  setup.expert = ring_sightings(kSeconds);
  setup.seed = 3;
  setup.iterations = 2;
  setup.threads = 2;
  setup.settings = learner::settings_for(kind, {{"discriminator-epochs", 1}});
  std::unique_ptr<learner::Method> method = take(kind.make(setup), "gail");
  for (int k = 1; !method->finished(); ++k) {
    method->iterate();
    const std::string name = "gail_iteration_" + std::to_string(k);
    kernel::CanonicalHasher policy;
    const Eigen::VectorXd& parameters = method->policy()->parameters();
    for (Eigen::Index j = 0; j < parameters.size(); ++j) policy.add_f64(parameters[j]);
    print((name + "_policy").c_str(), policy.digest());
    print((name + "_weights").c_str(), method->weight_hash());
  }
  const learner::FloatMlp trained = learner::to_float_mlp(*method->policy());
  const learner::QuantizedMlp quantized = take(learner::quantize_over_its_box(trained.mlp()), "quantize");
  std::vector<std::uint8_t> bytes(nn::model_file_bytes(quantized.mlp()));
  nn::write_model(quantized.mlp(), 20.0f, bytes.data(), bytes.size());
  kernel::CanonicalHasher hasher;
  hasher.add_bytes(bytes.data(), bytes.size());
  print("gail_int16_export_bytes", hasher.digest());
}

}  // namespace

int main() {
  kernel_runs();
  policy_runs();
  gail_run();
  return 0;
}
