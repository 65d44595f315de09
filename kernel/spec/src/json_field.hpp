// JsonField: a position in a parsed JSON document that knows its file and JSON path, so every typed read that
// fails throws a SpecFailure whose message names the file, the path and what was expected.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <string_view>

#include "kernel/expected.hpp"

namespace kernel::spec {

// Thrown inside the loaders only; each loader's entry point turns it into a Error value.
struct SpecFailure {
  std::string message;
};

class JsonField {
 public:
  // The document root of `file` (the path as the user gave it, for messages).
  JsonField(const nlohmann::json& value, std::string_view file) : value_(&value), file_(file), path_("") {}

  // The member `name` of this object; fails if this is not an object or the member is missing.
  JsonField member(std::string_view name) const;
  // Whether this object has member `name` (false for non-objects).
  bool has(std::string_view name) const;
  // Element `index` of this array.
  JsonField element(std::size_t index) const;
  // The number of elements of this array; fails if it is not an array.
  std::size_t array_size() const;

  // This value as a finite number.
  double number() const;
  // This value as a finite number >= 0 (or > 0 when `strictly_positive`).
  double non_negative_number(bool strictly_positive = false) const;
  // This value as an integer in [minimum, maximum]; a number with a fractional part fails.
  std::int64_t integer(std::int64_t minimum, std::int64_t maximum) const;
  // This value as a boolean.
  bool boolean() const;
  // This value as a non-empty string.
  std::string text() const;
  // This value as a string, which may be empty.
  std::string text_or_empty() const;

  // Throws a SpecFailure "<file>: <path>: <reason>".
  [[noreturn]] void fail(std::string_view reason) const;
  // The JSON path of this value, e.g. "roads[3].lanes[0].maxSpeed" ("(document)" for the root).
  std::string path() const { return path_.empty() ? "(document)" : path_; }
  const nlohmann::json& raw() const { return *value_; }

 private:
  JsonField(const nlohmann::json& value, std::string_view file, std::string path)
      : value_(&value), file_(file), path_(std::move(path)) {}
  std::string type_name() const;

  const nlohmann::json* value_;
  std::string_view file_;
  std::string path_;
};

// Parses `text` as JSON, throwing a SpecFailure "<file>:<line>:<column>: invalid JSON: ..." on a syntax error.
// Floating-point numbers get the values CityFlow's reader (rapidjson, default precision) gives them.
nlohmann::json parse_json_document(std::string_view text, std::string_view file);

}  // namespace kernel::spec
