// The report page without a browser: what each part prints, absent parts, the animation's data, and the
// atomic write.
#include "report/report.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/svg.h"
#include "report/animation.h"
#include "report/html.h"
#include "synthetic_report.h"

namespace sixbar::report {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sixbar_report_test_" + std::to_string(getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(fs::temp_directory_path() / ("sixbar_report_test_" + std::to_string(getpid())), ignored);
  }
};
[[maybe_unused]] ::testing::Environment* const cleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

TEST(Report, AnEmptyInputSaysOfEveryPartThatItIsAbsent) {
  const std::string page = render_report(ReportInput{});
  for (const char* id : {"table2", "fig3", "fig4", "table4", "generators", "fig7", "fig9", "errors", "animation"})
    EXPECT_TRUE(contains(page, std::string("<section id=\"") + id + "\">")) << id;
  EXPECT_EQ(occurrences(page, "class=\"absent\""), 9u) << page;
  EXPECT_FALSE(contains(page, "animation-data"));
}

TEST(Report, ThePageFetchesNothing) {
  const std::string page = render_report(test::synthetic_report());
  for (const char* reference : {"src=", "href=", "<link", "@import", "url(", "<iframe", "fetch(", "XMLHttpRequest"})
    EXPECT_FALSE(contains(page, reference)) << reference;
  EXPECT_EQ(occurrences(page, "<?xml"), 0u);  // inline SVG without its XML declaration
}

TEST(Report, TablesPrintTheValuesTheyAreGiven) {
  const ReportInput input = test::synthetic_report();
  const std::string page = render_report(input);
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_TRUE(contains(page, "<td>" + fixed(input.table2->fitted[j]->constant(), 6) + "</td>")) << j;
    EXPECT_TRUE(contains(page, "<td>" + fixed(input.table2->paper[j]->b().back(), 6) + "</td>")) << j;
    EXPECT_TRUE(contains(page, "<td>" + std::to_string(*input.table4->paper[j]->linkage_solutions) + "</td>")) << j;
  }
  EXPECT_TRUE(contains(page, "<td>2.2 h</td>"));  // the paper's synthesis time for psi_A
  for (const Generator& g : input.generators) {
    EXPECT_TRUE(contains(page, "<td>" + fixed(g.link_lengths[1].length, 4) + "</td>"));
    EXPECT_TRUE(contains(page, "<td>" + std::to_string(g.k) + "</td>"));
  }
  for (double d : input.errors->wingtip_distances) EXPECT_TRUE(contains(page, "<td>" + fixed(d, 3) + "</td>")) << d;
}

// A refined generator: the table gives the error as synthesized, the points where the refined one meets f
// and the error of the one built; a joint that was not refined says so. Without refinement, neither row.
TEST(Report, RefinedGeneratorsShowTheirErrorBeforeAndAfter) {
  ReportInput input = test::synthetic_report();
  std::string page = render_report(input);
  EXPECT_FALSE(contains(page, "structural error as synthesized"));
  EXPECT_FALSE(contains(page, "points meeting f"));
  input.generators[1].synthesized_structural_error = 0.123456;
  input.generators[1].refined_meets = 13;
  input.generators[1].structural_error = 0.004321;
  page = render_report(input);
  EXPECT_TRUE(contains(page, "structural error as synthesized"));
  EXPECT_TRUE(contains(page, "<td>0.12346</td>")) << page;
  EXPECT_TRUE(contains(page, "<td>13</td>"));
  EXPECT_TRUE(contains(page, "<td>0.00432</td>"));
  EXPECT_EQ(occurrences(page, "(not refined)"), input.generators.size() - 1);
}

TEST(Report, TextIsEscaped) {
  ReportInput input;
  input.title = "<b>&\"";
  input.notes = {"<script>alert(1)</script>"};
  const std::string page = render_report(input);
  EXPECT_FALSE(contains(page, "<b>&\""));
  EXPECT_TRUE(contains(page, "&lt;b&gt;&amp;&quot;"));
  EXPECT_FALSE(contains(page, "<script>alert"));
}

TEST(Report, APrebuiltDrawingStandsInForItsFigureAndMoreFiguresFollow) {
  ReportInput input = test::synthetic_report();
  io::SvgDocument drawing(100, 50);
  drawing.text({10, 20}, "prebuilt wingtip drawing");
  input.prebuilt.wingtip_path = drawing.str();
  input.more_figures.push_back({"generator poses", drawing.str()});
  const std::string page = render_report(input);
  const std::size_t fig9 = page.find("<section id=\"fig9\">"), end = page.find("</section>", fig9);
  ASSERT_NE(fig9, std::string::npos);
  EXPECT_EQ(occurrences(page.substr(fig9, end - fig9), "prebuilt wingtip drawing"), 1u);
  EXPECT_FALSE(contains(page.substr(fig9, end - fig9), "Wingtip path of the machine"));  // the typed series' heading
  EXPECT_TRUE(contains(page, "<section id=\"more-figures\"><h2>More figures</h2>"));
  EXPECT_EQ(occurrences(page, "prebuilt wingtip drawing"), 2u);
  EXPECT_EQ(occurrences(page, "<?xml"), 0u);
}

TEST(Report, NonFinitePointsAreLeftOutOfTheFigures) {
  ReportInput input;
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  input.wingtip_path = SpatialFigure{{Path3{"target", {{0, 0, 0}, {1, inf, 2}, {nan, 1, 1}, {2, 1, 0}}}}};
  input.joint_functions.push_back({trajectory::Joint::B, "samples", {{0, 1}, {1, nan}, {inf, 0}}, {}, {}});
  const std::string page = render_report(input);  // an infinite range would never end the chart's ticks
  const std::size_t fig4 = page.find("<section id=\"fig4\">"), animation = page.find("<section id=\"animation\">");
  const std::string figures = page.substr(fig4, animation - fig4);
  EXPECT_FALSE(contains(figures, "nan")) << figures;
  EXPECT_FALSE(contains(figures, "inf")) << figures;
}

TEST(Animation, TheDataInThePageAreTheFramesGiven) {
  const Animation a = *test::synthetic_report().animation;
  std::string dropped;
  const nlohmann::json json = nlohmann::json::parse(animation_json(a, &dropped));
  EXPECT_TRUE(dropped.empty()) << dropped;
  ASSERT_EQ(json["theta"].size(), a.crank_angle.size());
  ASSERT_EQ(json["chain"].size(), a.chain.size());
  ASSERT_EQ(json["generators"].size(), a.generators.size());
  for (std::size_t i = 0; i < a.chain.size(); ++i) {
    EXPECT_NEAR(json["theta"][i].get<double>(), a.crank_angle[i], 1e-5 * (1 + a.crank_angle[i]));
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(json["chain"][i][3][c].get<double>(), a.chain[i].wingtip[static_cast<std::size_t>(c)],
                  1e-5 * (1 + std::abs(a.chain[i].wingtip[static_cast<std::size_t>(c)])));
  }
  const GeneratorFrame& f = a.generators[1].frames[5];
  EXPECT_NEAR(json["generators"][1]["frames"][5][6][1].get<double>(), f.joints[6].y,
              1e-5 * (1 + std::abs(f.joints[6].y)));
  EXPECT_EQ(json["generators"][1]["joint"], "B");
}

TEST(Animation, APartWithTheWrongFrameCountIsLeftOutAndNamed) {
  Animation a = *test::synthetic_report().animation;
  a.generators[2].frames.pop_back();
  a.chain.pop_back();
  std::string dropped;
  const nlohmann::json json = nlohmann::json::parse(animation_json(a, &dropped));
  EXPECT_EQ(json["chain"].size(), 0u);
  EXPECT_EQ(json["generators"].size(), a.generators.size() - 1);
  EXPECT_TRUE(contains(dropped, "generator C")) << dropped;
  EXPECT_TRUE(contains(dropped, "the wing")) << dropped;
  ReportInput input;
  input.animation = a;
  EXPECT_TRUE(contains(render_report(input), "Not available: left out of the animation"));
}

TEST(WriteReport, WritesAtomicallyAndLeavesNoTemporaryFile) {
  const fs::path dir = scratch("write");
  const fs::path path = dir / "report.html";
  std::ofstream(path) << "old";
  const ReportInput input = test::synthetic_report();
  write_report(path, input);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), render_report(input));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(WriteReport, AFolderThatDoesNotExistIsRefusedByName) {
  const fs::path path = scratch("missing") / "no" / "report.html";
  try {
    write_report(path, ReportInput{});
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_TRUE(contains(e.what(), path.string())) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace sixbar::report
