// SimulationOutputs writes the same bytes whoever formats the rows: on the stepping thread alone, with a writer
// thread (the default hand-over), and with the stepping thread formatting every batch ahead of the writer (the
// path taken when the writer falls behind, forced here so that a run always takes it). A run dropped before its
// commit leaves its folder empty.
#include "formats/simulation_outputs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kernel/sim/sim_fixtures.hpp"
#include "support/test_files.hpp"

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs `model` for its duration into `folder` with every output but the summary; drops it without commit when
// `commit` is false.
void run_into(const kernel::Model& model, const std::string& folder, bool writer_thread,
              imin_app::SimulationOutputs::Formatting formatting, bool commit = true) {
  imin_app::RunLog header;
  header.version = "test";
  imin_app::SimulationOutputs outputs(model, folder, {true, true, false, true}, header, writer_thread, formatting);
  imin_app::OutputPoints points(model, outputs);
  kernel::Simulator simulator(model);
  kernel::State state(model);
  const std::int64_t steps = model.duration_ms / model.interval_ms;
  for (std::int64_t k = 0; k < steps; ++k) {
    simulator.step(state, &points);
    outputs.end_step(static_cast<std::size_t>(k + 1), state);
  }
  if (commit) outputs.commit(folder);
}

TEST(SimulationOutputs, EveryHandOverWritesTheSameBytes) {
  const kernel::Model model = imin_test::model_of("hangzhou_4x4", kernel::DriverKind::cityflow, 600);
  const imin_test::ScratchFolder folder("simulation_outputs");
  using Formatting = imin_app::SimulationOutputs::Formatting;
  const std::string single = folder.file("single"), writer = folder.file("writer"), ahead = folder.file("ahead");
  for (const std::string& f : {single, writer, ahead}) std::filesystem::create_directories(f);
  run_into(model, single, false, Formatting::writer_unless_behind);
  run_into(model, writer, true, Formatting::writer_unless_behind);
  run_into(model, ahead, true, Formatting::stepping_thread);
  for (const char* name : {"/dense.csv", "/sparse.csv", "/run.log"}) {
    const std::string expected = read_all(single + name);
    EXPECT_GT(expected.size(), 1000u) << name;
    EXPECT_EQ(read_all(writer + name), expected) << name << ", writer thread";
    EXPECT_EQ(read_all(ahead + name), expected) << name << ", formatted ahead by the stepping thread";
  }
}

TEST(SimulationOutputs, ARunDroppedBeforeItsCommitLeavesNothing) {
  const kernel::Model model = imin_test::model_of("hangzhou_4x4", kernel::DriverKind::cityflow, 300);
  const imin_test::ScratchFolder folder("simulation_outputs_dropped");
  run_into(model, folder.path().string(), true, imin_app::SimulationOutputs::Formatting::stepping_thread, false);
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

}  // namespace
