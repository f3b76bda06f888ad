// The one JSON reader: strict parsing with located errors, bounded messages, faithful values.

#include "auv/io/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "auv/fields.hpp"

namespace {

using auv::ConfigError;
using auv::io::Json;
using auv::io::JsonView;
using auv::io::ParseJson;

// the ConfigError ParseJson throws on `text`
ConfigError ErrorOf(const std::string& text) {
  try {
    ParseJson(text, "f.json");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text.substr(0, 80);
  return ConfigError("", "", "", "");
}

TEST(JsonTest, DuplicateKeysAreRefusedWithTheirPath) {
  const ConfigError e = ErrorOf(R"({"a": {"b": 1, "b": 2}})");
  EXPECT_EQ(e.file(), "f.json");
  EXPECT_EQ(e.path(), "/a/b");
  EXPECT_EQ(e.rule(), "duplicate key");
}

TEST(JsonTest, ANumberBeyondADoubleIsLocated) {
  const ConfigError e = ErrorOf(R"({"x": [1, {"y": 1e999}]})");
  EXPECT_EQ(e.path(), "/x/1/y");
  EXPECT_NE(e.rule().find("overflows a double"), std::string::npos);
}

TEST(JsonTest, ANumberBeyondADoubleIsLocatedEvenWhenItsTextAppearsEarlier) {
  // the same characters in a string and in a key before the number: the number itself is located
  // (the reader used to re-parse with the first occurrence of the text replaced, and then gave up
  // with nlohmann's raw "[json.exception.out_of_range.406] ..." message)
  for (const auto& [text, path] :
       std::vector<std::pair<std::string, std::string>>{{R"({"note": "1e999", "x": [2, 1e999]})", "/x/1"},
                                                        {R"({"1e999": 1e999})", "/1e999"},
                                                        {R"([[1], {"a": "-1e999"}, -1e999])", "/2"},
                                                        {"1e999", ""}}) {
    const ConfigError e = ErrorOf(text);
    EXPECT_EQ(e.path(), path) << text;
    EXPECT_EQ(e.rule(), "must be finite (the number overflows a double)") << text;
    EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ErrorOf(R"({"a": "-1e999", "b": -1e999})").value(), "-1e999");
}

TEST(JsonTest, ErrorsInLongArraysOfObjectsNameTheElement) {
  // 100,000 objects (a list of waypoints, say): the paths of a duplicate key and of too deep a
  // nesting name the element, counted as the reader goes
  std::string list = "[";
  for (int i = 0; i < 100000; ++i) list += std::string(i ? "," : "") + R"({"at": [1, 2, 3], "leg": "a"})";
  const ConfigError dup = ErrorOf(R"({"waypoints": )" + list + R"(, {"at": 1, "at": 2}]})");
  EXPECT_EQ(dup.path(), "/waypoints/100000/at");
  EXPECT_EQ(dup.value(), "\"at\"");
  EXPECT_EQ(dup.rule(), "duplicate key");
  const ConfigError deep = ErrorOf(list + "," + std::string(300, '[') + std::string(300, ']') + "]");
  EXPECT_EQ(deep.path().substr(0, 10), "/100000/0/");
  EXPECT_EQ(deep.path().size(), std::string("/100000").size() + 2 * 255);
  EXPECT_NE(deep.rule().find("nesting deeper than 256"), std::string::npos);
}

TEST(JsonTest, TheStrictReaderBuildsWhatAnIndependentParserBuilds) {
  std::string text = R"({"i": -7, "u": 18446744073709551615, "f": 0.30000000000000004, "e": 1e-320,
      "s": "a\u00e9\ud83d\ude00\n", "t": true, "n": null, "o": {}, "a": [], "deep": [[{"x": [1, {"y": 2}]}]],
      "list": [)";
  for (int i = 0; i < 1000; ++i) text += std::string(i ? "," : "") + "{\"k\": " + std::to_string(i) + ", \"v\": [0.5]}";
  text += "]}";
  const Json mine = ParseJson(text, "t.json");
  const nlohmann::json theirs = nlohmann::json::parse(text);
  EXPECT_EQ(mine.Dump(), theirs.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  EXPECT_TRUE(mine.member("u").is_integer());
  EXPECT_EQ(mine.member("list").size(), 1000u);
  EXPECT_EQ(mine.member("list")[999].member("k").integer(), 999);
}

TEST(JsonTest, NestingBeyondTheLimitIsAnErrorNotACrash) {
  // 100,000 levels, as in the fuzzing report: refused at level kMaxJsonDepth, nothing recursed
  const std::string deep = "{\"description\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const ConfigError e = ErrorOf(deep);
  EXPECT_NE(e.rule().find("nesting deeper than 256"), std::string::npos) << e.what();
  EXPECT_LT(std::string(e.what()).size(), 2000u);
  // 255 levels inside the object are fine
  const std::string ok = "{\"d\": " + std::string(255, '[') + std::string(255, ']') + "}";
  EXPECT_NO_THROW(ParseJson(ok, "ok.json"));
}

TEST(JsonTest, MalformedTextGivesOneShortLine) {
  const ConfigError e = ErrorOf("{\"name\": \"" + std::string(5000, 'x'));
  const std::string what = e.what();
  EXPECT_NE(what.find("malformed JSON"), std::string::npos);
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_LT(what.size(), 400u);
}

TEST(JsonTest, AByteOrderMarkIsAccepted) {
  const Json j = ParseJson("\xEF\xBB\xBF{\"a\": 1}", "bom.json");
  EXPECT_EQ(j.member("a").integer(), 1);
}

TEST(JsonTest, ShownIsAShortPrefixOfHugeValues) {
  Json big = Json::Array();
  for (int i = 0; i < 100000; ++i) big.Push(Json(i));
  const std::string s = big.view().Shown();
  EXPECT_LE(s.size(), 60u);
  EXPECT_EQ(s.rfind("[0,1,2,", 0), 0u);
  const Json deep = ParseJson(std::string(200, '[') + std::string(200, ']'), "deep.json");
  EXPECT_LE(deep.view().Shown().size(), 60u);
}

TEST(JsonTest, NumbersRoundTripExactlyAndNonFiniteBecomesNull) {
  const double x = 0.1 + 0.2;
  Json j = Json::Object({{"x", Json(x)}, {"nan", Json(std::nan(""))}, {"big", Json(1e308)}});
  const Json back = ParseJson(j.Dump(), "rt.json");
  EXPECT_EQ(back.member("x").number(), x);  // bit for bit
  EXPECT_TRUE(back.member("nan").is_null());
  EXPECT_EQ(back.member("big").number(), 1e308);
}

TEST(JsonTest, ObjectKeysAreSortedSoDumpsAreDeterministic) {
  Json a = Json::Object();
  a["b"] = Json(1);
  a["a"] = Json(2);
  EXPECT_EQ(a.Dump(), R"({"a":2,"b":1})");
}

TEST(JsonTest, AbsentMembersAreViewsOfNothing) {
  const Json j = ParseJson(R"({"a": null})", "n.json");
  EXPECT_TRUE(j.member("a").exists());
  EXPECT_TRUE(j.member("a").is_null());
  EXPECT_FALSE(j.member("b").exists());
  EXPECT_FALSE(j.member("b").member("c").exists());
  EXPECT_EQ(j.member("b").size(), 0u);
}

}  // namespace
