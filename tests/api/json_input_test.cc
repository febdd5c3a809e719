// JSON text from clients (api/json_input.h): RFC 8259 with a service's limits.
#include "api/json_input.h"

#include <gtest/gtest.h>

namespace aeroel::api {
namespace {

std::string rule(const Result<Json>& r) { return r.ok() ? "" : r.errors().front().rule; }

TEST(JsonInput, RefusesDepthRepeatedKeysNulAndTrailingBytes) {
  const auto deep = [](int n) { return std::string(n, '[') + std::string(n, ']'); };
  EXPECT_TRUE(parse_json_text("{\"a\": " + deep(kMaxJsonDepth - 1) + "}").ok());
  EXPECT_NE(rule(parse_json_text("{\"a\": " + deep(kMaxJsonDepth) + "}")).find("nested deeper than 64 levels at a"),
            std::string::npos);
  EXPECT_NE(rule(parse_json_text(deep(100000))).find("nested deeper"), std::string::npos);

  EXPECT_EQ(rule(parse_json_text(R"({"flow": {"mach": 0.8, "mach": 0.9}})")),
            "not accepted: the key flow.mach is given twice");
  EXPECT_TRUE(parse_json_text(R"({"a": {"x": 1}, "b": {"x": 1}, "c": [{"x": 1}, {"x": 2}]})").ok());

  EXPECT_EQ(rule(parse_json_text(std::string("{}\0{}", 5))), "not valid JSON (byte 3): a NUL byte");
  EXPECT_NE(rule(parse_json_text("{} x")).find("byte 4"), std::string::npos);
  EXPECT_NE(rule(parse_json_text("{\"k\": \"\xc3\x28\"}")).find("ill-formed UTF-8"), std::string::npos);
}

TEST(JsonInput, QuotedValuesAreBoundedAndAlwaysPrintable) {
  EXPECT_EQ(quoted(Json(std::string(500, 'x')), 20), "\"xxxxxxxxxxxxxxxx...");
  EXPECT_EQ(quoted(Json(std::string("\xff")), 20), "\"\xef\xbf\xbd\"");  // U+FFFD
}

}  // namespace
}  // namespace aeroel::api
