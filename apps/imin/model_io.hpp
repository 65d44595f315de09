// Reading .imn model files from disk for the command line: the bytes, checked by nn's reader, with errors that
// name the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "nn/model_file.hpp"

namespace imin_app {

// A model file read and checked, with the storage its layers point into.
struct LoadedModelFile {
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint32_t> storage;
  nn::Model model;
};

// Reads and checks the .imn file at `path`; the error is "<path>: <reason>".
kernel::Expected<LoadedModelFile> load_model_file(const std::string& path);

// Checks the bytes of an .imn file (`path` names it in errors).
kernel::Expected<LoadedModelFile> parse_model_file(std::vector<std::uint8_t> bytes, const std::string& path);

}  // namespace imin_app
