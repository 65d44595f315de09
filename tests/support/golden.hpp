// Golden files: compare a test's text output with a file under fixtures/golden/, print the replacement on a
// mismatch, and rewrite the file only when IMIN_UPDATE_GOLDEN=1 is set, which only tools/regen-golden does.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace imin_test {

// The fixtures/golden/ folder of the source tree this test binary was built from.
std::filesystem::path golden_root();

// Whether this run rewrites golden files instead of checking them (environment IMIN_UPDATE_GOLDEN=1).
bool golden_update_requested();

// Checks `actual` against `root/relative_path`. A mismatch or a missing file is a non-fatal test failure whose
// message names the first differing line and contains the complete replacement text. In update mode the file and
// a `<file>.manifest` (the test that made it and the command to remake it) are written atomically instead.
void expect_matches_golden(std::string_view relative_path, std::string_view actual,
                           const std::filesystem::path& root = golden_root());

}  // namespace imin_test
