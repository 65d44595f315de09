// The double that rapidjson's default parse (no kParseFullPrecisionFlag) gives for a JSON number, which is how
// CityFlow reads its config, roadnet and flow files. It is not always the correctly rounded value: a significand
// of more than 15 digits goes through a 64-bit integer (and past 2^53 through double steps) and is then scaled
// by a correctly rounded power of ten, two roundings (`-1.3739999999999999` gives one ulp above strtod's). A
// CityFlow scenario read with these values runs on CityFlow's own lane geometry, to the last bit (docs/KERNEL.md).
#pragma once

#include <string_view>

namespace kernel::spec {

// rapidjson's default-precision value of the JSON number `text` (a token the JSON grammar accepts, e.g. "-26.45",
// "1e-3", "12"); +-inf where its scaling overflows.
double rapidjson_default_double(std::string_view text);

}  // namespace kernel::spec
