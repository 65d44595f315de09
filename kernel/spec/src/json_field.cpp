// JsonField: typed, path-tracking reads of a parsed JSON document with one-line errors.
#include "json_field.hpp"

#include "rapidjson_number.hpp"

#include <cmath>

namespace kernel::spec {

std::string JsonField::type_name() const {
  switch (value_->type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return value_->get_ref<const std::string&>().empty() ? "an empty string" : "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

void JsonField::fail(std::string_view reason) const {
  throw SpecFailure{std::string(file_) + ": " + path() + ": " + std::string(reason)};
}

JsonField JsonField::member(std::string_view name) const {
  if (!value_->is_object()) fail("expected an object, got " + type_name());
  const auto found = value_->find(name);
  const std::string child_path = path_.empty() ? std::string(name) : path_ + "." + std::string(name);
  if (found == value_->end()) {
    throw SpecFailure{std::string(file_) + ": " + child_path + ": missing (required field)"};
  }
  return JsonField(*found, file_, child_path);
}

bool JsonField::has(std::string_view name) const { return value_->is_object() && value_->contains(name); }

std::size_t JsonField::array_size() const {
  if (!value_->is_array()) fail("expected an array, got " + type_name());
  return value_->size();
}

JsonField JsonField::element(std::size_t index) const {
  if (index >= array_size()) fail("has no element " + std::to_string(index));
  return JsonField((*value_)[index], file_, path_ + "[" + std::to_string(index) + "]");
}

double JsonField::number() const {
  if (!value_->is_number()) fail("expected a number, got " + type_name());
  const double value = value_->get<double>();
  if (!std::isfinite(value)) fail("expected a finite number");
  return value;
}

double JsonField::non_negative_number(bool strictly_positive) const {
  const double value = number();
  if (strictly_positive && !(value > 0.0)) fail("expected a number > 0, got " + value_->dump());
  if (!strictly_positive && value < 0.0) fail("expected a number >= 0, got " + value_->dump());
  return value;
}

std::int64_t JsonField::integer(std::int64_t minimum, std::int64_t maximum) const {
  const double value = number();
  if (value != std::floor(value)) fail("expected a whole number, got " + value_->dump());
  if (value < static_cast<double>(minimum) || value > static_cast<double>(maximum)) {
    fail("expected a whole number in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " +
         value_->dump());
  }
  return static_cast<std::int64_t>(value);
}

bool JsonField::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + type_name());
  return value_->get<bool>();
}

std::string JsonField::text_or_empty() const {
  if (!value_->is_string()) fail("expected a string, got " + type_name());
  return value_->get<std::string>();
}

std::string JsonField::text() const {
  std::string value = text_or_empty();
  if (value.empty()) fail("expected a non-empty string");
  return value;
}

namespace {

// "file:line:column" of byte `offset` (0-based) of `text`, as an editor counts them.
std::string place_in(std::string_view text, std::string_view file, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::string(file) + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

// nlohmann-json's DOM builder with one change: a floating-point number gets the value rapidjson's default parse
// gives its text (CityFlow's reader), not the correctly rounded one.
class RapidjsonValuedDom {
 public:
  explicit RapidjsonValuedDom(nlohmann::json& result) : dom_(result, true) {}
  bool null() { return dom_.null(); }
  bool boolean(bool value) { return dom_.boolean(value); }
  bool number_integer(nlohmann::json::number_integer_t value) { return dom_.number_integer(value); }
  bool number_unsigned(nlohmann::json::number_unsigned_t value) { return dom_.number_unsigned(value); }
  bool number_float(nlohmann::json::number_float_t, const std::string& text) {
    return dom_.number_float(rapidjson_default_double(text), text);
  }
  bool string(std::string& value) { return dom_.string(value); }
  bool binary(nlohmann::json::binary_t& value) { return dom_.binary(value); }
  bool start_object(std::size_t elements) { return dom_.start_object(elements); }
  bool key(std::string& value) { return dom_.key(value); }
  bool end_object() { return dom_.end_object(); }
  bool start_array(std::size_t elements) { return dom_.start_array(elements); }
  bool end_array() { return dom_.end_array(); }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& error) {
    return dom_.parse_error(position, token, error);  // throws `error`
  }

 private:
  nlohmann::detail::json_sax_dom_parser<nlohmann::json> dom_;
};

nlohmann::json parse_json_document(std::string_view text, std::string_view file) {
  try {
    nlohmann::json document;
    RapidjsonValuedDom builder(document);
    nlohmann::json::sax_parse(text.begin(), text.end(), &builder);
    return document;
  } catch (const nlohmann::json::parse_error& error) {
    // The parser reports a 1-based byte offset.
    std::string reason = error.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line L, column C: ".
    const std::size_t colon = reason.find(": ");
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw SpecFailure{place_in(text, file, error.byte == 0 ? 0 : error.byte - 1) + ": invalid JSON: " + reason};
  } catch (const nlohmann::json::out_of_range& error) {
    // A number too large for a double ("number overflow parsing '1e999'"): name it and where it is.
    const std::string reason = error.what();
    const std::size_t open = reason.find('\'');
    const std::size_t close = open == std::string::npos ? open : reason.find('\'', open + 1);
    const std::string token = close == std::string::npos ? std::string() : reason.substr(open + 1, close - open - 1);
    const std::size_t at = token.empty() ? 0 : text.find(token);
    throw SpecFailure{place_in(text, file, at == std::string_view::npos ? 0 : at) + ": invalid JSON: number " + token +
                      " is not finite; expected a finite number"};
  }
}

}  // namespace kernel::spec
