// .imn model files on disk for the command line: reading (the bytes, checked by nn's reader, with errors that name
// the file) and writing a trained network as the float32 model nn/ and the kernel run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/methods/method.hpp"
#include "learner/nets/trainable_mlp.hpp"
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

// The .imn bytes of `network` as float32, with next speed = action x `output_scale` (m/s; 1 for an interpolator).
std::string model_file_bytes(const learner::TrainableMlp& network, double output_scale);

// Where a trained model's interpolator goes: beside it, `<out without .imn>.interpolator.imn`.
std::string interpolator_model_path(const std::string& out);

// Writes what training produced: the policy to `out` (and an interpolator beside it) as .imn, or the calibrated
// Krauss parameters as a Krauss parameter file; returns the paths written ("a.imn and a.interpolator.imn").
std::string write_trained_result(const learner::TrainedResult& result, const std::string& out);

}  // namespace imin_app
