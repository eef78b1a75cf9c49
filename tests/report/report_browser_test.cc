// report.html in a real browser: headless Chromium opens pages written from synthetic data.
//
// How it checks, and why that way: the page's first script records every uncaught error, unhandled
// rejection and console.error in the attribute data-report-errors of <html>, and the last scripts set
// data-animation-ready and data-report-ready. `chromium --dump-dom` prints the DOM after the load event,
// so its text says whether any script failed, whatever the browser's logging format. report.html#frame=N
// draws frame N synchronously and stops, so two dumps show two frames' geometry. The screenshot taken in
// the same run, decoded by tests/report/png_colours.py (zlib only), tells a drawn page from a blank one.
// Each browser start takes seconds, so there are three. Skipped (GTEST_SKIP) when no chromium is installed.
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "report/report.h"
#include "synthetic_report.h"

namespace sixbar::report {
namespace {

namespace fs = std::filesystem;

// The browser's path: $SIXBAR_CHROMIUM, or chromium / chromium-browser on PATH; empty when none.
std::string find_chromium() {
  if (const char* chosen = std::getenv("SIXBAR_CHROMIUM")) return chosen;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
      if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    start = end + 1;
  }
  return "";
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Runs a shell command and returns its standard output (stderr goes to `log`).
std::string run(const std::string& command, const fs::path& log, int* status) {
  FILE* pipe = popen((command + " 2>>" + quoted(log.string())).c_str(), "r");
  std::string out;
  if (!pipe) return out;
  std::array<char, 8192> buffer;
  std::size_t got;
  while ((got = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), got);
  *status = pclose(pipe);
  return out;
}

std::string html_element(const std::string& dom) {
  const std::size_t start = dom.find("<html"), end = dom.find('>', start);
  return start == std::string::npos ? "" : dom.substr(start, end - start + 1);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The value of attribute `name` of the element with id `id`, as the DOM dump prints it.
std::string attribute_of(const std::string& dom, const std::string& id, const std::string& name) {
  std::smatch m;
  const std::regex element("<[a-z]+ [^>]*id=\"" + id + "\"[^>]*>");
  if (!std::regex_search(dom, m, element)) return "";
  const std::string tag = m.str();
  std::smatch value;
  if (!std::regex_search(tag, value, std::regex(" " + name + "=\"([^\"]*)\""))) return "";
  return value[1];
}

// The page's scripts all ran, and none reported an error.
void expect_scripts_ran(const std::string& dom) {
  const std::string html = html_element(dom);
  EXPECT_TRUE(contains(html, "data-report-ready=\"1\"")) << html;
  EXPECT_TRUE(contains(html, "data-animation-ready=\"1\"")) << html;
  EXPECT_FALSE(contains(html, "data-report-errors"))
      << html << "\n" << dom.substr(std::min(dom.size(), dom.find("report-errors")), 2000);
}

class ReportInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sixbar_report_browser_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    if (!std::getenv("SIXBAR_KEEP_TEST_FILES")) fs::remove_all(dir_, ignored);
  }
  void SetUp() override {
    chromium_ = find_chromium();
    if (chromium_.empty()) GTEST_SKIP() << "chromium is not installed: the page was not opened in a browser";
  }
  // The DOM of `page` after the load event; with `screenshot`, a 1000 x 1400 screenshot too. The browser has
  // a profile of its own and is killed after 60 s if it hangs.
  std::string open(const fs::path& page, const std::string& fragment, const fs::path& screenshot = {}) const {
    std::string command = "timeout 60 " + quoted(chromium_) +
                          " --headless=new --no-sandbox --disable-gpu --no-first-run --disable-dev-shm-usage"
                          " --disable-extensions --mute-audio --hide-scrollbars --window-size=1000,1400"
                          " --user-data-dir=" + quoted((dir_ / "profile").string());
    if (!screenshot.empty()) command += " --screenshot=" + quoted(screenshot.string());
    command += " --dump-dom " + quoted("file://" + page.string() + fragment);
    int status = -1;
    const std::string dom = run(command, dir_ / "browser.log", &status);
    EXPECT_EQ(status, 0) << "see " << (dir_ / "browser.log");
    return dom;
  }

  std::string chromium_;
  static inline fs::path dir_;
};

TEST_F(ReportInBrowser, ScriptsRunTwoFramesDifferAndThePageIsNotBlank) {
  const fs::path page = dir_ / "report.html", shot = dir_ / "screenshot.png";
  write_report(page, test::synthetic_report());
  const std::string first = open(page, "#frame=0", shot), later = open(page, "#frame=40");
  expect_scripts_ran(first);
  expect_scripts_ran(later);
  EXPECT_TRUE(contains(html_element(first), "data-animation-frame=\"0\"")) << html_element(first);
  EXPECT_TRUE(contains(html_element(later), "data-animation-frame=\"40\"")) << html_element(later);
  for (const char* id : {"wing-cephalad-chain", "wing-lateral-chain", "generator-A-crank", "generator-D-crank"}) {
    const std::string a = attribute_of(first, id, "points"), b = attribute_of(later, id, "points");
    EXPECT_FALSE(a.empty()) << id;
    EXPECT_FALSE(b.empty()) << id;
    EXPECT_NE(a, b) << id;
  }

  if (access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/python3 to decode the screenshot";
  ASSERT_TRUE(fs::exists(shot));
  const std::string decoder = std::string(SIXBAR_SOURCE_DIR) + "/tests/report/png_colours.py";
  int status = -1;
  const std::string colours =
      run("/usr/bin/python3 " + quoted(decoder) + " " + quoted(shot.string()), dir_ / "decode.log", &status);
  ASSERT_EQ(status, 0) << colours;
  EXPECT_GT(std::stoi(colours), 16) << "a blank page has one or two colours";
}

TEST_F(ReportInBrowser, APageWithPartsMissingRunsItsScriptsToo) {
  ReportInput input = test::synthetic_report();
  input.animation->chain.clear();                 // no wing
  input.animation->generators[2].frames.pop_back();  // one generator's frames do not fit
  input.wingtip_path.reset();
  input.errors.reset();
  const fs::path page = dir_ / "partial.html";
  write_report(page, input);
  const std::string dom = open(page, "#frame=3");
  expect_scripts_ran(dom);
  EXPECT_TRUE(contains(html_element(dom), "data-animation-frame=\"3\"")) << html_element(dom);
  EXPECT_TRUE(attribute_of(dom, "wing-cephalad-chain", "points").empty());
  EXPECT_FALSE(attribute_of(dom, "generator-A-crank", "points").empty());
  EXPECT_TRUE(attribute_of(dom, "generator-C-crank", "points").empty());
  EXPECT_TRUE(contains(dom, "Not available: left out of the animation: generator C"));
}

}  // namespace
}  // namespace sixbar::report
