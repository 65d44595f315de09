// Every reader against its inputs on disk: each seed of fixtures/fuzz-seeds/ is accepted (so the probes reach the
// readers' accepting paths), and each input of fixtures/bad-inputs/ — the findings of fuzzing and hand-made
// cases — is refused with one clear line, with no promise broken. Run under ASan + UBSan too.
#include "reader_probe.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The files of fixtures/<set>/<reader>/, sorted.
std::vector<fs::path> inputs(const std::string& set, const std::string& reader) {
  std::vector<fs::path> files;
  const fs::path folder = fs::path(IMIN_SOURCE_DIR) / "fixtures" / set / reader;
  if (!fs::is_directory(folder)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ReaderProbe, EverySeedIsAccepted) {
  for (const std::string& reader : imin_fuzz::reader_names()) {
    const std::vector<fs::path> seeds = inputs("fuzz-seeds", reader);
    EXPECT_FALSE(seeds.empty()) << "no seed for " << reader;
    for (const fs::path& seed : seeds) {
      const std::vector<std::uint8_t> bytes = bytes_of(seed);
      const imin_fuzz::ProbeOutcome outcome = imin_fuzz::probe_reader(reader, bytes.data(), bytes.size());
      EXPECT_TRUE(outcome.accepted) << seed << ": " << outcome.message;
      EXPECT_EQ(outcome.violation, "") << seed;
    }
  }
}

TEST(ReaderProbe, EveryBadInputIsRefusedClearly) {
  std::size_t count = 0;
  for (const std::string& reader : imin_fuzz::reader_names()) {
    for (const fs::path& input : inputs("bad-inputs", reader)) {
      const std::vector<std::uint8_t> bytes = bytes_of(input);
      const imin_fuzz::ProbeOutcome outcome = imin_fuzz::probe_reader(reader, bytes.data(), bytes.size());
      EXPECT_FALSE(outcome.accepted) << input;
      EXPECT_EQ(outcome.violation, "") << input;
      ++count;
    }
  }
  EXPECT_GT(count, 0u);
  // Every folder of fixtures/bad-inputs/ is a reader's: a misnamed folder would silently test nothing.
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(IMIN_SOURCE_DIR) / "fixtures/bad-inputs")) {
    if (!entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    EXPECT_NE(std::find(imin_fuzz::reader_names().begin(), imin_fuzz::reader_names().end(), name),
              imin_fuzz::reader_names().end())
        << "fixtures/bad-inputs/" << name << " is not a reader's name";
  }
}

TEST(ReaderProbe, ABrokenPromiseIsReported) {
  // A refusal that does not name the file would be a violation: a reader the probe does not know is one too.
  const std::uint8_t none[1] = {0};
  EXPECT_NE(imin_fuzz::probe_reader("no_such_reader", none, 0).violation, "");
  const std::string empty_roadnet;
  const imin_fuzz::ProbeOutcome refused =
      imin_fuzz::probe_reader("cityflow_roadnet", reinterpret_cast<const std::uint8_t*>(empty_roadnet.data()), 0);
  EXPECT_FALSE(refused.accepted);
  EXPECT_EQ(refused.message.rfind(imin_fuzz::kInputName, 0), 0u) << refused.message;
}

}  // namespace
