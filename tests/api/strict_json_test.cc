#include "api/strict_json.h"

#include <string>

#include <catch2/catch.hpp>

namespace reachgraph::api {
namespace {

// The error parseStrictJson throws for the text; fails the test when it throws none.
JsonSyntaxError refusal(const std::string& text) {
  try {
    (void)parseStrictJson(text);
  } catch (const JsonSyntaxError& e) {
    return e;
  }
  FAIL("accepted: " << text.substr(0, 80));
  return JsonSyntaxError(0, "");
}

std::string nested(int depth) {
  return std::string(static_cast<std::size_t>(depth), '[') +
         std::string(static_cast<std::size_t>(depth), ']');
}

TEST_CASE("strict JSON accepts plain RFC 8259 documents") {
  const auto dut =
      parseStrictJson(R"( {"a": [1, -2.5e3, true, null, "\u00e9\ud83d\ude00"], "b": {}} )");
  CHECK(dut["a"][0] == 1);
  CHECK(dut["a"][1] == -2500.0);
  CHECK(dut["a"][4] == "\xC3\xA9\xF0\x9F\x98\x80");
  CHECK(dut["b"].is_object());
  CHECK(parseStrictJson("18446744073709551615").get<std::uint64_t>() == 18446744073709551615u);
  CHECK(parseStrictJson("-9223372036854775808").get<std::int64_t>() ==
        std::numeric_limits<std::int64_t>::min());
  CHECK(parseStrictJson("\"caf\xC3\xA9\"") == "caf\xC3\xA9");
  CHECK(parseStrictJson("1e308").get<double>() == 1e308);
  // The same member name in different objects is no duplicate.
  CHECK(parseStrictJson(R"({"a": {"a": {"a": 1}}, "b": [{"a": 1}, {"a": 2}]})")["b"][1]["a"] == 2);
}

TEST_CASE("strict JSON refuses a byte-order mark") {
  const auto e = refusal("\xEF\xBB\xBF{}");
  CHECK(e.offset() == 0);
  CHECK_THAT(e.what(), Catch::Contains("byte-order mark"));
}

TEST_CASE("strict JSON refuses duplicate member names at any depth") {
  SECTION("top level") {
    const auto e = refusal(R"({"a": 1, "a": 2})");
    CHECK(e.offset() == 9);
    CHECK_THAT(e.what(),
               Catch::Contains("duplicate member name \"a\"") && Catch::Contains("byte 9"));
  }
  SECTION("nested in an array of objects") {
    const std::string text = R"({"x": [{"b": 1}, {"c": 1, "seed": 2, "seed": 3}]})";
    const auto e = refusal(text);
    CHECK(e.offset() == text.find("\"seed\": 3"));
    CHECK_THAT(e.what(), Catch::Contains("\"seed\""));
  }
  SECTION("escaped names that decode to the same string") {
    const std::string text = R"({"a\"b": 1, "a\u0022b": 2})";
    const auto e = refusal(text);
    CHECK(e.offset() == text.find("\"a\\u0022b\""));
    CHECK_THAT(e.what(), Catch::Contains(R"("a\"b")"));
  }
}

TEST_CASE("strict JSON refuses NaN and Infinity") {
  CHECK_THAT(refusal("[NaN]").what(), Catch::Contains("invalid literal"));
  CHECK(refusal("[NaN]").offset() == 1);
  CHECK_THAT(refusal(R"({"x": Infinity})").what(), Catch::Contains("invalid literal"));
  CHECK_THAT(refusal("-Infinity").what(), Catch::Contains("invalid number"));
  CHECK_THAT(refusal("nan").what(), Catch::Contains("invalid literal"));
}

TEST_CASE("strict JSON refuses numbers that overflow a double") {
  const auto e = refusal(R"({"r": 1e999})");
  CHECK(e.offset() == 6);
  CHECK_THAT(e.what(), Catch::Contains("1e999"));
  CHECK(refusal("-1e999").offset() == 0);
  CHECK_THAT(refusal("[0.5, 2E+400]").what(), Catch::Contains("2E+400"));
  CHECK_THROWS_AS(parseStrictJson("1" + std::string(400, '0')), JsonSyntaxError);
}

TEST_CASE("strict JSON refuses invalid UTF-8") {
  CHECK(refusal("\"\xFF\"").offset() == 1);
  CHECK(refusal("[\"ok\", \"\xC3\"]").offset() == 8);    // truncated sequence
  CHECK(refusal("\"\xC0\xAF\"").offset() == 1);          // overlong "/"
  CHECK(refusal("\"\xED\xA0\x80\"").offset() == 1);      // an encoded surrogate
  CHECK(refusal("\"\xF4\x90\x80\x80\"").offset() == 1);  // above U+10FFFF
  CHECK_THAT(refusal("{\"\xE9t\xE9\": 1}").what(), Catch::Contains("invalid UTF-8"));
  CHECK_THROWS_AS(parseStrictJson(R"("\ud800")"), JsonSyntaxError);  // lone surrogate escape
}

TEST_CASE("strict JSON refuses bytes after the value") {
  CHECK(refusal("{} x").offset() == 3);
  CHECK_THAT(refusal("{} x").what(), Catch::Contains("end of input"));
  CHECK_THROWS_AS(parseStrictJson("1 2"), JsonSyntaxError);
  CHECK_THROWS_AS(parseStrictJson("{}{}"), JsonSyntaxError);
  // nlohmann's lexer would take the NUL for the end of the input.
  CHECK(refusal(std::string("{}\0junk", 7)).offset() == 2);
  CHECK_THROWS_AS(parseStrictJson(std::string("[\"a\0\"]", 6)), JsonSyntaxError);
  CHECK_NOTHROW(parseStrictJson("{} \r\n\t "));
}

TEST_CASE("strict JSON refuses comments, empty text and other syntax errors") {
  CHECK_THROWS_AS(parseStrictJson("/* c */ {}"), JsonSyntaxError);
  CHECK_THROWS_AS(parseStrictJson("{} // c"), JsonSyntaxError);
  CHECK_THROWS_AS(parseStrictJson(""), JsonSyntaxError);
  CHECK_THROWS_AS(parseStrictJson("[1,]"), JsonSyntaxError);
  CHECK_THROWS_AS(parseStrictJson("{'a': 1}"), JsonSyntaxError);
  CHECK_THROWS_AS(parseStrictJson("\"tab\there\""), JsonSyntaxError);
  CHECK(refusal("[1,]").offset() == 3);
}

TEST_CASE("strict JSON accepts nesting 64 deep and refuses 65") {
  CHECK_NOTHROW(parseStrictJson(nested(64)));
  const auto e = refusal(nested(65));
  CHECK(e.offset() == 64);
  CHECK_THAT(e.what(), Catch::Contains("deeper than 64"));
  std::string objects;
  for (int i = 0; i < 65; ++i) objects += "{\"a\":";
  objects += "1" + std::string(65, '}');
  CHECK_THAT(refusal(objects).what(), Catch::Contains("deeper than 64"));
}

TEST_CASE("strict JSON refuses 100000 nested arrays without crashing") {
  CHECK(refusal(std::string(100000, '[')).offset() == 64);
  CHECK(refusal(nested(100000)).offset() == 64);
}

TEST_CASE("strict JSON parses a wide array of objects in linear time") {
  // parse()'s callback rescans the parent after each object; 200000 objects would take minutes.
  std::string text = "[";
  for (int i = 0; i < 200000; ++i) text += i ? ",{\"k\":1}" : "{\"k\":1}";
  text += "]";
  CHECK(parseStrictJson(text).size() == 200000);
}

}  // namespace
}  // namespace reachgraph::api
