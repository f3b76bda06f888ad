// Field tables read, written and documented: one table, every kind of field, every error located.

#include "auv/io/field_io.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using auv::ConfigError;
using auv::FieldVisitor;
using auv::Presence;
using auv::io::Json;
using auv::io::ParseJson;

struct Inner {
  double gain{1.0};
  void VisitFields(FieldVisitor& v) { v.Field("gain", &gain, auv::Positive(), "-", "a gain", Presence::kRequired); }
};

struct Sample {
  enum class Mode { kA, kB };
  static constexpr std::array<const char*, 2> kModeNames{"a", "b"};
  double x{1.5};
  int n{3};
  Eigen::Vector2d v{1.0, 2.0};
  std::vector<double> xs{0.5};
  std::map<std::string, double> weights{{"e_l", 1.0}};
  std::string name{"s"};
  std::vector<std::string> names;
  bool flag{true};
  Mode mode{Mode::kB};
  Inner inner;
  std::vector<Inner> list;
  std::map<std::string, Inner> map;

  void VisitFields(FieldVisitor& f) {
    f.Field("x", &x, auv::Closed(0.0, 10.0), "m", "a length");
    f.Field("n", &n, auv::Closed(1, 100), "-", "a count");
    f.Field("v", &v, auv::AnyFinite(), "m", "a pair");
    f.Field("xs", &xs, auv::NonNegative(), "-", "numbers", Presence::kOptional, 1);
    f.Field("weights", &weights, auv::NonNegative(), "-", "weights");
    f.Text("name", &name, "a name");
    f.Texts("names", &names, "names");
    f.Flag("flag", &flag, "a flag");
    f.Choice("mode", &mode, kModeNames, "a mode");
    f.Object("inner", &inner, "Inner", "nested");
    f.Objects("list", &list, "Inner", "a list", Presence::kOptional, true);
    f.ObjectMap("map", &map, "Inner", "a map");
  }
};

Sample Read(const std::string& text) {
  const Json j = ParseJson(text, "s.json");
  Sample s;
  auv::io::ReadStruct(j, {"s.json", ""}, &s);
  return s;
}

std::string ErrorOf(const std::string& text) {
  try {
    Read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FieldIoTest, EveryKindOfFieldIsRead) {
  const Sample s = Read(R"({"x": 2, "n": 7, "v": [3, 4], "xs": [1, 2], "weights": {"e_b": 2}, "name": "t",
    "names": ["p", "q"], "flag": false, "mode": "a", "inner": {"gain": 5}, "list": [{"gain": 2}, {"gain": 3}],
    "map": {"k": {"gain": 9}}})");
  EXPECT_EQ(s.x, 2.0);
  EXPECT_EQ(s.n, 7);
  EXPECT_EQ(s.v, Eigen::Vector2d(3, 4));
  EXPECT_EQ(s.xs, (std::vector<double>{1, 2}));
  EXPECT_EQ(s.weights.size(), 1u);  // the file's map replaces the default
  EXPECT_EQ(s.weights.at("e_b"), 2.0);
  EXPECT_EQ(s.names, (std::vector<std::string>{"p", "q"}));
  EXPECT_FALSE(s.flag);
  EXPECT_EQ(s.mode, Sample::Mode::kA);
  EXPECT_EQ(s.inner.gain, 5.0);
  ASSERT_EQ(s.list.size(), 2u);
  EXPECT_EQ(s.list[1].gain, 3.0);
  EXPECT_EQ(s.map.at("k").gain, 9.0);
}

TEST(FieldIoTest, OmittedFieldsKeepTheirDefaultsAndOneObjectMayStandForAList) {
  const Sample s = Read(R"({"list": {"gain": 4}})");
  EXPECT_EQ(s.x, 1.5);
  EXPECT_EQ(s.n, 3);
  ASSERT_EQ(s.list.size(), 1u);
  EXPECT_EQ(s.list[0].gain, 4.0);
}

TEST(FieldIoTest, EveryErrorNamesTheFileThePathTheValueAndTheRule) {
  struct Case {
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      {R"({"x": "2"})", "s.json: /x: must be a number (got \"2\")"},
      {R"({"x": 11})", "s.json: /x: must be finite and in [0, 10] (got 11)"},
      {R"({"n": 2.5})", "s.json: /n: must be an integer (got 2.5)"},
      {R"({"n": 0})", "s.json: /n: must be an integer in [1, 100] (got 0)"},
      {R"({"n": 99999999999})", "s.json: /n: must be an integer in [1, 100] (got 99999999999)"},
      {R"({"v": [1]})", "s.json: /v: must be an array of 2 numbers (got [1])"},
      {R"({"v": [1, "a"]})", "s.json: /v/1: must be a number (got \"a\")"},
      {R"({"xs": []})", "s.json: /xs: must be an array of at least 1 numbers (got [])"},
      {R"({"weights": {"e_l": -1}})", "s.json: /weights/e_l: must be finite and >= 0 (got -1)"},
      {R"({"name": 3})", "s.json: /name: must be a string (got 3)"},
      {R"({"names": ["a", 1]})", "s.json: /names/1: must be a string (got 1)"},
      {R"({"flag": 1})", "s.json: /flag: must be true or false (got 1)"},
      {R"({"mode": "c"})", "s.json: /mode: must be one of \"a\", \"b\" (got \"c\")"},
      {R"({"inner": {}})", "s.json: /inner/gain: required field is missing"},
      {R"({"inner": {"gain": 1, "gian": 2}})", "s.json: /inner/gian: unknown field (known fields: gain) (got 2)"},
      {R"({"list": [{"gain": 1}, {"gain": 0}]})", "s.json: /list/1/gain: must be finite and > 0 (got 0)"},
      {R"({"list": 3})", "s.json: /list: must be an array of Inner objects (or one) (got 3)"},
      {R"({"map": {"k": []}})", "s.json: /map/k: must be a JSON object (got [])"},
      {R"({"typo": 1})", "s.json: /typo: unknown field"},
      {R"([1])", "s.json: /: must be a JSON object (got [1])"},
  };
  for (const Case& c : cases) {
    const std::string what = ErrorOf(c.text);
    EXPECT_NE(what.find(c.expect), std::string::npos) << c.text << "\n  got: " << what;
  }
}

// a list of at most 3 elements, and one without a limit; Counted counts the visits of its fields
struct Counted {
  static inline int visits = 0;
  double gain{1.0};
  void VisitFields(FieldVisitor& v) {
    ++visits;
    v.Field("gain", &gain, auv::Positive(), "-", "a gain");
  }
};
struct Capped {
  std::vector<Counted> few;
  std::vector<Counted> many;
  void VisitFields(FieldVisitor& f) {
    f.Objects("few", &few, "Counted", "at most 3", Presence::kOptional, false, 3);
    f.Objects("many", &many, "Counted", "no limit");
  }
};

TEST(FieldIoTest, AListBeyondItsLimitIsRefusedBeforeAnyElementIsRead) {
  auto list = [](int n) {
    std::string t = "[";
    for (int i = 0; i < n; ++i) t += std::string(i ? "," : "") + R"({"gain": 2})";
    return t + "]";
  };
  auto read = [](const std::string& text) {
    Capped c;
    auv::io::ReadStruct(ParseJson(text, "c.json"), {"c.json", ""}, &c);
    return c;
  };
  EXPECT_EQ(read(R"({"few": )" + list(3) + "}").few.size(), 3u);
  EXPECT_EQ(read(R"({"many": )" + list(1000) + "}").many.size(), 1000u);  // no limit by default
  Counted::visits = 0;
  try {
    read(R"({"few": )" + list(1000) + "}");
    ADD_FAILURE() << "a list of 1000 was read";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "c.json: /few: must be an array of at most 3 Counted objects (got 1000 elements)");
  }
  EXPECT_EQ(Counted::visits, 0);  // refused by its size: no element was converted
  // the rule checker of Validate() knows the limit too
  Capped code;
  code.few.resize(4);
  try {
    auv::CheckFieldRules(code, "capped");
    ADD_FAILURE() << "a list of 4 passed the rules";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/few");
    EXPECT_EQ(e.rule(), "must be an array of at most 3 Counted objects");
  }
}

TEST(FieldIoTest, WrittenFieldsReadBackToTheSameValues) {
  Sample s;
  s.x = 0.1 + 0.2;
  s.names = {"a"};
  s.list = {Inner{2.0}};
  s.map["m"] = Inner{7.0};
  const std::string text = auv::io::ToJson(s).Dump();
  const Sample back = Read(text);
  EXPECT_EQ(back.x, s.x);
  EXPECT_EQ(back.names, s.names);
  EXPECT_EQ(back.list[0].gain, 2.0);
  EXPECT_EQ(back.map.at("m").gain, 7.0);
  EXPECT_EQ(auv::io::ToJson(back).Dump(), text);
}

TEST(FieldIoTest, DocumentationListsEveryFieldAndEachNestedTypeOnce) {
  const std::string md = auv::io::FieldDocs("Sample", "intro", Sample{});
  for (const char* f : {"`x`",
                        "`n`",
                        "`v`",
                        "`xs`",
                        "`weights`",
                        "`name`",
                        "`names`",
                        "`flag`",
                        "`mode`",
                        "`inner`",
                        "`list`",
                        "`map`"}) {
    EXPECT_NE(md.find(f), std::string::npos) << f;
  }
  EXPECT_NE(md.find("integer in [1, 100]"), std::string::npos) << md;
  EXPECT_NE(md.find("**required**"), std::string::npos) << md;
  // Inner is used three times and documented once
  EXPECT_EQ(md.find("#### Inner"), md.rfind("#### Inner"));
}

}  // namespace
