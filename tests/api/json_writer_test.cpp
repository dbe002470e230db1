// SPDX-License-Identifier: MIT
// to_json_text: compact JSON that parses back to the value it was made from,
// numbers in shortest round-trip form, always valid JSON.

#include "aerocalc/api/json_writer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

using aerocalc::api::to_json_text;
using nlohmann::json;

constexpr int kRandomDoubles = 10000;
constexpr std::uint64_t kSeed = 20240611;  // fixed: a failure reproduces

json reparse(const json& value) { return json::parse(to_json_text(value)); }

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// The double the text of `x` parses back to.
double double_round_trip(double x) { return reparse(json(x)).get<double>(); }

TEST(JsonWriter, Scalars) {
  EXPECT_EQ(to_json_text(json(nullptr)), "null");
  EXPECT_EQ(to_json_text(json(true)), "true");
  EXPECT_EQ(to_json_text(json(false)), "false");
  EXPECT_EQ(to_json_text(json(0)), "0");
  EXPECT_EQ(to_json_text(json(-17)), "-17");
  EXPECT_EQ(to_json_text(json("x")), "\"x\"");
  EXPECT_EQ(to_json_text(json::object()), "{}");
  EXPECT_EQ(to_json_text(json::array()), "[]");
}

TEST(JsonWriter, CompactWithSortedKeys) {
  const json doc = {{"b", 1}, {"a", {true, nullptr, "x", 2.5}}, {"c", json::object()}};
  EXPECT_EQ(to_json_text(doc), R"({"a":[true,null,"x",2.5],"b":1,"c":{}})");
}

TEST(JsonWriter, NestedDocumentRoundTrips) {
  const json doc = {
      {"name", "quote \" backslash \\ slash / tab \t newline \n cr \r"},
      {"control", std::string("nul\0 one\x01 unit-sep\x1f del\x7f", 24)},
      {"unicode", "é ∂ ✈ 𝄞 \u00a0 \u2028"},
      {"numbers", {0, -1, 2.5, -0.125, 1e-300, 6.02214076e23, 1.0 / 3.0}},
      {"nested", {{"deeper", {{"deepest", {1, {2, {3, json::array()}}}}}}, {"empty", json::object()}}},
      {"flags", {true, false, nullptr}},
      {"key \"with\" quotes\\", "v"},
  };
  EXPECT_EQ(reparse(doc), doc);
  // And the text is what json::dump makes of the same value, up to number spelling.
  EXPECT_EQ(json::parse(doc.dump()), reparse(doc));
}

TEST(JsonWriter, EveryControlCharacterIsEscaped) {
  std::string all;
  for (int c = 0; c < 0x20; ++c) all += static_cast<char>(c);
  const std::string text = to_json_text(json(all));
  for (char c : text) EXPECT_GE(static_cast<unsigned char>(c), 0x20u) << "raw control character in " << text;
  EXPECT_EQ(json::parse(text).get<std::string>(), all);
}

TEST(JsonWriter, InvalidUtf8StillGivesValidJsonWithReplacementCharacters) {
  const std::string bad = "ok \xff\xfe mid \xc3 end \xe2\x82";  // stray bytes and truncated sequences
  const json doc = {{"value", bad}, {std::string("key\xff"), 1}};
  const std::string text = to_json_text(doc);
  json back;
  ASSERT_NO_THROW(back = json::parse(text)) << text;
  const std::string value = back["value"].get<std::string>();
  EXPECT_NE(value.find("\xEF\xBF\xBD"), std::string::npos);  // U+FFFD
  EXPECT_EQ(value.rfind("ok ", 0), 0u);
  EXPECT_NE(value.find(" mid "), std::string::npos);
  EXPECT_TRUE(back.contains("key\xEF\xBF\xBD")) << text;
}

TEST(JsonWriter, Integers) {
  const json doc = {std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max(),
                    std::numeric_limits<std::uint64_t>::max(), 0, -1, 1};
  EXPECT_EQ(to_json_text(doc), "[-9223372036854775808,9223372036854775807,18446744073709551615,0,-1,1]");
  EXPECT_EQ(reparse(doc), doc);
}

TEST(JsonWriter, ShortestNumberSpelling) {
  EXPECT_EQ(to_json_text(json(0.1)), "0.1");
  EXPECT_EQ(to_json_text(json(2.5)), "2.5");
  EXPECT_EQ(to_json_text(json(1e23)), "1e+23");
  EXPECT_EQ(to_json_text(json(5e-324)), "5e-324");
  EXPECT_EQ(to_json_text(json(1.7976931348623157e308)), "1.7976931348623157e+308");
  EXPECT_EQ(to_json_text(json(1000.0)), "1000");
}

TEST(JsonWriter, ExtremeDoublesRoundTripBitForBit) {
  const double denorm_min = std::numeric_limits<double>::denorm_min();
  for (const double x : {5e-324, -5e-324, 1.7976931348623157e308, -1.7976931348623157e308,
                         std::numeric_limits<double>::min(), std::nextafter(std::numeric_limits<double>::min(), 0.0),
                         denorm_min * 3, 2.2250738585072009e-308, 0.1, 1.0 / 3.0, 9007199254740993.0,
                         18446744073709551616.0, 1.2345678901234567e21, 1e15, 123456789012345680000.0, 0.0}) {
    EXPECT_EQ(bits(double_round_trip(x)), bits(x)) << x << " -> " << to_json_text(json(x));
  }
}

// Regression test for a fixed bug (was at api/src/json_writer.cpp:34). Before the fix: std::to_chars writes -0.0 as "-0",
// which JSON readers (nlohmann, Python) parse as the integer 0: the sign is
// lost. json::dump writes "-0.0".
TEST(JsonWriter, NegativeZeroRoundTripsBitForBit) {
  EXPECT_EQ(bits(double_round_trip(-0.0)), bits(-0.0)) << to_json_text(json(-0.0));
}

TEST(JsonWriter, RandomDoublesRoundTripBitForBit) {
  std::mt19937_64 random(kSeed);
  int subnormals = 0, tested = 0;
  std::vector<double> values;
  while (static_cast<int>(values.size()) < kRandomDoubles) {
    std::uint64_t pattern = random();
    if (values.size() % 10 == 0) pattern &= 0x800FFFFFFFFFFFFFull;  // exponent 0: subnormal
    const double x = std::bit_cast<double>(pattern);
    if (!std::isfinite(x) || x == 0.0) continue;  // zeros have their own tests
    values.push_back(x);
  }
  std::string failures;
  for (const double x : values) {
    ++tested;
    if (std::fpclassify(x) == FP_SUBNORMAL) ++subnormals;
    const double back = double_round_trip(x);
    if (bits(back) != bits(x) && failures.size() < 2000)
      failures += to_json_text(json(x)) + " -> " + json(back).dump() + "\n";
  }
  EXPECT_EQ(tested, kRandomDoubles);
  EXPECT_GE(subnormals, kRandomDoubles / 10);
  EXPECT_TRUE(failures.empty()) << failures;
}

TEST(JsonWriter, DoublesInsideArraysRoundTrip) {
  std::mt19937_64 random(kSeed + 1);
  std::uniform_real_distribution<double> altitude(-5000.0, 90000.0);
  std::vector<double> values(1000);
  for (auto& v : values) v = altitude(random);
  const json back = reparse(json{{"altitude", values}});
  ASSERT_EQ(back["altitude"].size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_EQ(bits(back["altitude"][i].get<double>()), bits(values[i])) << i;
}

TEST(JsonWriter, NonFiniteDoubleIsNull) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(to_json_text(json(std::numeric_limits<double>::quiet_NaN())), "null");
  EXPECT_EQ(to_json_text(json(inf)), "null");
  EXPECT_EQ(to_json_text(json({1.5, inf, -inf, std::nan("")})), "[1.5,null,null,null]");
  EXPECT_EQ(to_json_text(json{{"x", -inf}}), R"({"x":null})");
}

}  // namespace
