// report.html in a real browser: headless Chromium opens the page written from synthetic data.
//
// How it checks, and why that way: the page's first script records every uncaught error, unhandled
// rejection and console.error in the attribute data-report-errors of <html>, and the last scripts set
// data-animation-ready and data-report-ready. `chromium --dump-dom` prints the DOM after the load event,
// so its text says whether any script failed, whatever the browser's logging format. report.html#frame=N
// draws frame N synchronously and stops, so two dumps show two frames' geometry. A screenshot decoded by
// tests/report/png_colours.py (zlib only) tells a drawn page from a blank one.
// Skipped (GTEST_SKIP) when no chromium is installed.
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

class ReportInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sixbar_report_browser_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    page_ = dir_ / "report.html";
    write_report(page_, test::synthetic_report());
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    if (!std::getenv("SIXBAR_KEEP_TEST_FILES")) fs::remove_all(dir_, ignored);
  }
  void SetUp() override {
    chromium_ = find_chromium();
    if (chromium_.empty()) GTEST_SKIP() << "chromium is not installed: the page was not opened in a browser";
  }
  // The browser with a profile of its own, killed after 60 s if it hangs.
  std::string browser(const std::string& arguments) const {
    return "timeout 60 " + quoted(chromium_) +
           " --headless=new --no-sandbox --disable-gpu --no-first-run --disable-dev-shm-usage --disable-extensions"
           " --mute-audio --user-data-dir=" + quoted((dir_ / "profile").string()) + " " + arguments;
  }
  // The DOM after the load event.
  std::string dump_dom(const std::string& fragment) const {
    int status = -1;
    const std::string dom =
        run(browser("--dump-dom " + quoted("file://" + page_.string() + fragment)), dir_ / "browser.log", &status);
    EXPECT_EQ(status, 0) << "see " << (dir_ / "browser.log");
    return dom;
  }

  std::string chromium_;
  static inline fs::path dir_, page_;
};

std::string html_element(const std::string& dom) {
  const std::size_t start = dom.find("<html"), end = dom.find('>', start);
  return start == std::string::npos ? "" : dom.substr(start, end - start + 1);
}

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

// One test for both, so that ctest (a process a test) starts the browser twice for them, not four times.
TEST_F(ReportInBrowser, ScriptsRunWithoutErrorsAndTwoFramesDiffer) {
  const std::string first = dump_dom("#frame=0"), later = dump_dom("#frame=40");
  for (const std::string* dom : {&first, &later}) {
    const std::string html = html_element(*dom);
    EXPECT_NE(html.find("data-report-ready=\"1\""), std::string::npos) << html;
    EXPECT_NE(html.find("data-animation-ready=\"1\""), std::string::npos) << html;
    EXPECT_EQ(html.find("data-report-errors"), std::string::npos)
        << html << "\n" << dom->substr(dom->find("report-errors"), 2000);
  }
  EXPECT_NE(html_element(first).find("data-animation-frame=\"0\""), std::string::npos) << html_element(first);
  EXPECT_NE(html_element(later).find("data-animation-frame=\"40\""), std::string::npos) << html_element(later);
  for (const char* id : {"wing-cephalad-chain", "wing-lateral-chain", "generator-A-crank", "generator-D-crank"}) {
    const std::string a = attribute_of(first, id, "points"), b = attribute_of(later, id, "points");
    EXPECT_FALSE(a.empty()) << id;
    EXPECT_FALSE(b.empty()) << id;
    EXPECT_NE(a, b) << id;
  }
}

TEST_F(ReportInBrowser, TheScreenshotIsNotBlank) {
  if (access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/python3 to decode the screenshot";
  const fs::path shot = dir_ / "screenshot.png";
  int status = -1;
  run(browser("--hide-scrollbars --window-size=1000,1400 --screenshot=" + quoted(shot.string()) + " " +
              quoted("file://" + page_.string() + "#frame=10")),
      dir_ / "browser.log", &status);
  ASSERT_EQ(status, 0);
  ASSERT_TRUE(fs::exists(shot));
  const std::string decoder = std::string(SIXBAR_SOURCE_DIR) + "/tests/report/png_colours.py";
  const std::string colours =
      run("/usr/bin/python3 " + quoted(decoder) + " " + quoted(shot.string()), dir_ / "decode.log", &status);
  ASSERT_EQ(status, 0) << colours;
  EXPECT_GT(std::stoi(colours), 16) << "a blank page has one or two colours";
}

}  // namespace
}  // namespace sixbar::report
