// TrajectoryRowFormatter writes every row byte for byte as append_trajectory_row (the reference, std::to_chars
// for every number) does, over whole runs whose numbers repeat and change (queues, cruising, the ring's placed
// vehicles, a model with more vehicles than its cache has entries), and its cached numbers are std::to_chars's
// for any bits.
#include "formats/trajectory_row_formatter.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>

#include "formats/trajectory_csv.hpp"
#include "kernel/sim/sim_fixtures.hpp"

namespace {

struct Compare final : kernel::ObservationSink {
  const kernel::Model& model;
  imin_app::TrajectoryRowFormatter formatter;
  std::vector<char> buffer;
  std::size_t rows = 0;
  Compare(const kernel::Model& m, std::size_t entries)
      : model(m), formatter(m, entries), buffer(formatter.max_row_bytes()) {}
  void on_point(const kernel::DensePoint& p) override {
    std::string reference;
    imin_app::append_trajectory_row(model, p, reference);
    char* end = formatter.format(p, buffer.data());
    ASSERT_LE(static_cast<std::size_t>(end - buffer.data()) + 24, buffer.size()) << "the row overran its room";
    ASSERT_EQ(std::string(buffer.data(), end), reference) << "row " << rows;
    ++rows;
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
};

void expect_rows_as_reference(const kernel::Model& model, std::size_t least_rows, std::size_t entries = 8192) {
  kernel::Simulator simulator(model);
  kernel::State state(model);
  Compare compare(model, entries);
  const std::int64_t steps = model.duration_ms / model.interval_ms;
  for (std::int64_t k = 0; k < steps && !testing::Test::HasFatalFailure(); ++k) simulator.step(state, &compare);
  EXPECT_GE(compare.rows, least_rows);
}

TEST(TrajectoryRowFormatter, WritesHangzhouRowsAsTheReferenceDoes) {
  const kernel::Model model = imin_test::model_of("hangzhou_4x4", kernel::DriverKind::cityflow, 1200);
  expect_rows_as_reference(model, 300000);
  // With 16 cache entries for its thousand vehicles, entries change hands on almost every row.
  expect_rows_as_reference(model, 300000, 16);
}

TEST(TrajectoryRowFormatter, WritesRingAndIntersectionRowsAsTheReferenceDoes) {
  kernel::ModelOptions noisy;
  noisy.idm_spread = 0.1;
  noisy.idm_accel_noise_mps2 = 0.3;
  expect_rows_as_reference(imin_test::model_of("ring", kernel::DriverKind::idm, 300, noisy), 5000);
  expect_rows_as_reference(imin_test::model_of("intersection", kernel::DriverKind::krauss, 300), 5000);
}

TEST(TrajectoryRowFormatter, CachedNumbersAreToCharsForAnyBits) {
  std::mt19937_64 random(7);
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             1e22,
                             1e-7,
                             123456789012345678.0,
                             0.1,
                             1.0 / 3.0,
                             20,
                             1000,
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::denorm_min(),
                             1.9999999999999998,
                             100000.0};
  imin_app::CachedNumber cache;
  const auto expect_as_to_chars = [&](double value) {
    char reference[64];
    char* reference_end = std::to_chars(reference, reference + sizeof reference, value).ptr;
    char text[64];
    char* end = imin_app::write_cached_number(value, cache, text);
    ASSERT_EQ(std::string(text, end), std::string(reference, reference_end))
        << "bits " << std::bit_cast<std::uint64_t>(value);
  };
  for (const double value : specials) {
    expect_as_to_chars(value);
    expect_as_to_chars(value);  // the second time from the cache
  }
  for (int k = 0; k < 200000; ++k) {
    const std::uint64_t bits = random();
    const double value = std::bit_cast<double>(bits);
    if (!std::isfinite(value)) continue;
    expect_as_to_chars(value);
  }
}

}  // namespace
