// The CFM checkpoint: a round trip keeps every double bit for bit (a resumed search replays the exact losses), and
// each malformed field is refused with the path and the field or entry.
#include "calibration_checkpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/test_files.hpp"

namespace {

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CalibrationCheckpoint, ARoundTripKeepsEveryBit) {
  imin_test::ScratchFolder folder("calibration_checkpoint");
  imin_app::CalibrationCheckpoint c{"cfm-ts", 18446744073709551615ull, {}};
  c.evaluated.push_back({{0.1 + 0.2, std::nextafter(4.0, 5.0), 1.0 / 3.0}, 12.345678901234567});
  c.evaluated.push_back({{1e-300, 7.0, 2.5}, 0.0});
  write_text(folder.file("run.ckpt"), imin_app::calibration_checkpoint_text(c));
  const kernel::Expected<imin_app::CalibrationCheckpoint> back = imin_app::read_calibration_checkpoint(folder.file("run.ckpt"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back.value().method, "cfm-ts");
  EXPECT_EQ(back.value().seed, c.seed);
  ASSERT_EQ(back.value().evaluated.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.value().evaluated[k].parameters.max_speed_mps, c.evaluated[k].parameters.max_speed_mps);
    EXPECT_EQ(back.value().evaluated[k].parameters.max_accel_mps2, c.evaluated[k].parameters.max_accel_mps2);
    EXPECT_EQ(back.value().evaluated[k].parameters.max_decel_mps2, c.evaluated[k].parameters.max_decel_mps2);
    EXPECT_EQ(back.value().evaluated[k].loss, c.evaluated[k].loss);
  }
}

TEST(CalibrationCheckpoint, MalformedFieldsAreRefusedByName) {
  imin_test::ScratchFolder folder("calibration_checkpoint_bad");
  const std::string path = folder.file("run.ckpt");
  const auto refusal = [&](const std::string& text) {
    write_text(path, text);
    const kernel::Expected<imin_app::CalibrationCheckpoint> c = imin_app::read_calibration_checkpoint(path);
    return c.ok() ? std::string("accepted") : c.error().message;
  };
  const std::string head = R"({"format": "imin-calibration-checkpoint", "version": 1, "method": "cfm-rs", "seed": 1, )";
  EXPECT_EQ(refusal("[1, 2]"), path + ": not a JSON object");
  EXPECT_EQ(refusal(R"({"format": "imin-krauss-parameters"})"), path + ": format: expected \"imin-calibration-checkpoint\"");
  EXPECT_EQ(refusal(R"({"format": "imin-calibration-checkpoint", "version": 2})"), path + ": version: expected 1");
  EXPECT_EQ(refusal(R"({"format": "imin-calibration-checkpoint", "version": 1, "method": "cfm-rs", "seed": -1})"),
            path + ": seed: expected a non-negative integer");
  EXPECT_EQ(refusal(head + R"("evaluated": 3})"), path + ": evaluated: expected an array");
  EXPECT_EQ(refusal(head + R"("evaluated": [[1, 2, 3, 4], [1, 2, 3]]})"),
            path + ": evaluated[1]: expected [max_speed_mps, max_accel_mps2, max_decel_mps2, loss]");
  EXPECT_EQ(refusal(head + R"("evaluated": [[1, 2, "x", 4]]})"), path + ": evaluated[0]: expected 4 finite numbers");
  EXPECT_EQ(refusal(head + R"("evaluated": [[1, 2, 3, 4]]})"), "accepted");
}

}  // namespace
