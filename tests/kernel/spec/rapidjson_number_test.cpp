// kernel::spec::rapidjson_default_double against the values rapidjson itself gives (Tencent/rapidjson, default
// parse flags, printed with %a by a program built outside the repository on 2026-12-22), including where they are
// not the correctly rounded ones.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>

#include "rapidjson_number.hpp"

namespace {

struct Case {
  const char* text;
  double rapidjson;
};

TEST(RapidjsonNumber, GivesRapidjsonsDefaultPrecisionValues) {
  const Case cases[] = {
      {"-1.3739999999999999", -0x1.5fbe76c8b4396p+0},  // strtod: ...395p+0
      {"0.3680000000000003", 0x1.78d4fdf3b646p-2},
      {"-26.45", -0x1.a733333333333p+4},
      {"3.141592653589793238462643", 0x1.921fb54442d18p+1},
      {"1e-3", 0x1.0624dd2f1a9fcp-10},
      {"1.5E+2", 0x1.2cp+7},
      {"-0.000123456789012345678", -0x1.02e85be180b74p-13},
      {"123456789012345678901234567890", 0x1.8ee90ff6c373dp+96},  // strtod: ...73ep+96
      {"9007199254740993.5", 0x1p+53},                            // strtod: 0x1.0000000000001p+53
      {"0.1", 0x1.999999999999ap-4},
      {"2.2250738585072014e-308", 0x1p-1022},
      {"4.9e-324", 0x0.0000000000001p-1022},
      {"1.7976931348623157e308", 0x1.fffffffffffffp+1023},
      {"12", 12.0},
      {"0.30000000000000004", 0x1.3333333333334p-2},
      {"299792.458e-3", 0x1.2bcade8709742p+8},
      {"7.0e-400", 0.0},
  };
  for (const Case& c : cases) {
    const double got = kernel::spec::rapidjson_default_double(c.text);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(c.rapidjson))
        << c.text << ": " << std::hexfloat << got << ", rapidjson " << c.rapidjson;
  }
  // Where it matters, it is not strtod's.
  EXPECT_NE(kernel::spec::rapidjson_default_double("-1.3739999999999999"), std::strtod("-1.3739999999999999", nullptr));
}

}  // namespace
