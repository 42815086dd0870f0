// report.html opens from disk in headless Chromium (no network), renders, and every plot is
// present and non-empty (the page's own check, read back from the rendered DOM).
#include <regex>

#include <gtest/gtest.h>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::fresh_dir;
using testing::read_file;
using testing::run_navbench;

std::string render_dom(const std::filesystem::path& html, const std::filesystem::path& profile) {
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --user-data-dir=" + profile.string() +
      " --virtual-time-budget=5000 --dump-dom file://" + html.string() + " 2>/dev/null";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

TEST(Report, RendersInHeadlessChromiumWithEveryPlotDrawn) {
  ASSERT_EQ(std::system("command -v chromium >/dev/null 2>&1"), 0)
      << "chromium is not installed (./navbench.sh test installs it, cmake/packages.txt)";
  const auto dir = fresh_dir("report");
  const auto r = run_navbench("run --suite standard --seeds 2 --quiet --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_file(dir / "report.html");
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // only the SVG namespace: no network
  EXPECT_EQ(html.find("https://"), std::string::npos);
  const std::string dom = render_dom(dir / "report.html", dir / "chromium-profile");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("data-plots=\"(\\d+)\" data-plots-ok=\"(\\d+)\""))) << dom.substr(0, 500);
  // 14 scenarios x (top view, east, height, error against time and against distance, the
  // headline metric over seeds), the outage error growth of the GNSS walk, of the walk with
  // outages and of the car's tunnel, and the disturbance timeline and study of each of the
  // two disturbance walks
  EXPECT_EQ(m[1].str(), "91");
  EXPECT_EQ(m[2].str(), m[1].str());
  // the first screen: the gate's verdict, the summary matrix and the headline
  EXPECT_NE(dom.find("Not gated"), std::string::npos);
  EXPECT_LT(dom.find("Summary"), dom.find("<h2>thesis_out_and_back</h2>"));
  EXPECT_NE(dom.find("class=\"matrix\""), std::string::npos);
  EXPECT_LT(html.size(), 1'500'000u);  // tracks are decimated: the report stays light
  EXPECT_NE(dom.find("Calibration against the answer key"), std::string::npos);
  EXPECT_NE(dom.find("GNSS outages shaded"), std::string::npos);
  EXPECT_NE(dom.find("class=\"shade\""), std::string::npos);
  EXPECT_NE(dom.find("Magnetic disturbance timeline"), std::string::npos);
  EXPECT_NE(dom.find("Error growth during GNSS outages"), std::string::npos);
  EXPECT_NE(dom.find("Position error against distance travelled"), std::string::npos);
  EXPECT_NE(dom.find("Disturbance study"), std::string::npos);
  EXPECT_NE(dom.find("Realism: the simulated recordings beside real data"), std::string::npos);  // issue 15
  // a screenshot of the first screen: the summary is drawn (a blank page is one colour and
  // compresses to a few kilobytes)
  const auto png = dir / "first_screen.png";
  const std::string shot = "chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking "
                           "--disable-component-update --disable-sync --user-data-dir=" + (dir / "chromium-profile").string() +
                           " --window-size=1400,1000 --screenshot=" + png.string() + " file://" + (dir / "report.html").string() +
                           " >/dev/null 2>&1";
  ASSERT_EQ(std::system(shot.c_str()), 0);
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 40'000u);
}

}  // namespace
}  // namespace navbench
