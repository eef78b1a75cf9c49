#include "io/json_file.h"

#include <gtest/gtest.h>

namespace sixbar::io {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFile, MalformedTextReportsLineAndColumn) {
  std::string msg = error_of([] { parse_json_text("{\n  \"a\": 1,\n  \"b\": ]\n}", "x.json"); });
  EXPECT_NE(msg.find("x.json: line 3, column 8"), std::string::npos) << msg;
}

TEST(JsonFile, MissingFieldIsNamed) {
  Json j = Json::parse(R"({"chain": {"l1": 1}})");
  std::string msg = error_of([&] { require_number(j["chain"], "l2", "motion.json: chain"); });
  EXPECT_EQ(msg, "motion.json: chain: missing field 'l2'");
}

TEST(JsonFile, MistypedFieldIsNamed) {
  Json j = Json::parse(R"({"l1": "long"})");
  std::string msg = error_of([&] { require_number(j, "l1", "m.json: chain"); });
  EXPECT_EQ(msg, "m.json: chain.l1: expected a number, found string");
  // At the top of a file the item follows the file name after ": ", never glued to it (issue 26).
  EXPECT_EQ(error_of([&] { require_number(j, "l1", "tasks.json"); }), "tasks.json: l1: expected a number, found string");
}

TEST(JsonFile, NumberArrayChecksSizeAndEntries) {
  Json j = Json::parse(R"([1, 2, "x"])");
  EXPECT_EQ(error_of([&] { as_number_array(j, "wrist[0]", 2); }), "wrist[0]: expected 2 entries, found 3");
  EXPECT_EQ(error_of([&] { as_number_array(j, "wrist[0]"); }), "wrist[0][2]: expected a number, found string");
  EXPECT_EQ(as_number_array(Json::parse("[1.5, -2]"), "v"), (std::vector<double>{1.5, -2}));
}

TEST(JsonFile, UnreadableFileIsAnError) {
  EXPECT_NE(error_of([] { load_json_file("/nonexistent/motion.json"); }).find("cannot open"), std::string::npos);
}

TEST(JsonFile, DuplicateKeysAreRefusedWithTheirObject) {
  EXPECT_EQ(error_of([] { parse_json_text(R"({"phi": [0], "phi": [1]})", "t.json"); }),
            "t.json: the key 'phi' appears twice");
  EXPECT_EQ(error_of([] { parse_json_text(R"({"chain": {"l1": 1, "l2": 2, "l1": 3}})", "m.json"); }),
            "m.json: chain: the key 'l1' appears twice");
  // The same key in two different objects is no duplicate.
  EXPECT_EQ(parse_json_text(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 3}, {"x": 4}]})", "ok.json")["c"][1]["x"], 4);
}

TEST(JsonFile, UnknownFieldsAreNamedWithTheKnownOnes) {
  const Json j = Json::parse(R"({"type": "TRR", "extra": 1})");
  EXPECT_EQ(error_of([&] { require_known_fields(j, {"type", "l1"}, "m.json: chain"); }),
            "m.json: chain: unknown field 'extra' (known: type, l1)");
}

TEST(JsonFile, IntegersThatDoNotFitAnIntAreRefusedNotWrapped) {
  const Json j = Json::parse(R"({"D": 1000000000000, "E": -3000000000})");
  EXPECT_EQ(error_of([&] { require_integer(j, "D", "m.json: orders"); }),
            "m.json: orders.D: the integer 1000000000000 is too large");
  EXPECT_NE(error_of([&] { require_integer(j, "E", "m.json: orders"); }), "");
}

TEST(JsonFile, AFolderGivenAsAnInputIsNamed) {
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_EQ(error_of([&] { load_json_file(dir); }), dir.string() + ": is a folder, not a file");
}

}  // namespace
}  // namespace sixbar::io
