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
  std::string msg = error_of([&] { require_number(j, "l1", "chain"); });
  EXPECT_EQ(msg, "chain.l1: expected a number, found string");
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

}  // namespace
}  // namespace sixbar::io
