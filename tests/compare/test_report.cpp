// The report's pieces: escaping, base64, SVG plots, the HTML and metrics.json of a whole
// comparison, the index page. (Rendering in a browser: test_report_render.cpp.)
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "graintwin/compare/html_text.h"
#include "graintwin/compare/metrics_json.h"
#include "graintwin/compare/report_html.h"
#include "graintwin/compare/svg_plot.h"
#include "graintwin/core/error.h"
#include "report_fixture.h"

using namespace graintwin;
using namespace graintwin::compare;

namespace {

size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// A file in the test's output directory (created).
std::string out(const std::string& name) {
  std::filesystem::create_directories(GRAINTWIN_COMPARE_TEST_DIR);
  return std::string(GRAINTWIN_COMPARE_TEST_DIR) + "/" + name;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("HTML escaping and base64 (RFC 4648 vectors)", "[compare][report]") {
  CHECK(htmlEscape("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&#39;");
  CHECK(base64Encode("") == "");
  CHECK(base64Encode("f") == "Zg==");
  CHECK(base64Encode("fo") == "Zm8=");
  CHECK(base64Encode("foo") == "Zm9v");
  CHECK(base64Encode("foob") == "Zm9vYg==");
  CHECK(base64Encode("fooba") == "Zm9vYmE=");
  CHECK(base64Encode("foobar") == "Zm9vYmFy");
  CHECK(base64Encode(std::string("\xff\xfe\x00", 3)) == "//4A");
}

TEST_CASE("nice ticks are 1-2-5 steps covering the range", "[compare][report]") {
  const auto t = niceTicks(0.0, 9.3);
  REQUIRE(t.size() == 5);  // step 2
  CHECK(t.front() == 0);
  CHECK(t[1] == Approx(2));
  CHECK(t.back() == Approx(8));
  const auto u = niceTicks(-0.013, 0.021, 6);  // raw step 0.0057: 0.01
  REQUIRE(u.size() == 4);
  CHECK(u.front() == Approx(-0.01));
  CHECK(u[1] - u[0] == Approx(0.01));
  CHECK(niceTicks(0, 0.021, 6)[1] == Approx(0.005));  // raw step 0.0035
}

TEST_CASE("an SVG plot has axes and ticks and labels and a legend and one line per series",
          "[compare][report]") {
  SvgPlot p;
  p.id = "plot-x";
  p.title = "T <1>";
  p.x_label = "x (mm)";
  p.y_label = "h (mm)";
  p.series.push_back({"exp & co", {0, 1, 2}, {0, 1, 0}, "#123456", false});
  p.series.push_back({"sim", {0, 1, std::nan(""), 3}, {0, 2, 1, 0}, "#654321", true});
  const std::string svg = renderSvg(p);
  CHECK(svg.rfind("<svg xmlns='http://www.w3.org/2000/svg'", 0) == 0);
  CHECK_THAT(svg, Catch::Contains("id='plot-x'"));
  CHECK_THAT(svg, Catch::Contains("T &lt;1&gt;"));
  CHECK_THAT(svg, Catch::Contains("exp &amp; co"));
  CHECK(occurrences(svg, "class='series'") == 3);    // the NaN splits the second line
  CHECK(occurrences(svg, "stroke-dasharray") == 3);  // 2 dashed pieces + its legend line
  CHECK(occurrences(svg, "class='tick'") >= 6);
  SvgPlot empty;
  empty.series.push_back({"none", {std::nan("")}, {1}, "#000", false});
  CHECK_THROWS_AS(renderSvg(empty), Error);
}

TEST_CASE("the report holds every section escaped and self-contained", "[compare][report]") {
  const Comparison c = test::sampleComparison();
  const std::string html = reportHtml(c);
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK_THAT(html, Catch::Contains("id='plot-profile'"));
  CHECK_THAT(html, Catch::Contains("id='plot-force'"));
  CHECK_THAT(html, Catch::Contains("id='plot-profile-difference'"));
  CHECK_THAT(html, Catch::Contains("id='plot-force-difference'"));
  CHECK_THAT(html, Catch::Contains("id='metrics'"));
  CHECK_THAT(html, Catch::Contains("id='vision-error'"));
  CHECK_THAT(html, Catch::Contains("id='alignment'"));
  CHECK_THAT(html, Catch::Contains("id='anchors'"));
  CHECK_THAT(html, Catch::Contains("id='tolerances'"));
  CHECK_THAT(html, Catch::Contains("h = 200 mm, t_f = 0.202 s"));  // sqrt(2 x 0.2 / g) = 0.20196
  CHECK(occurrences(html, "src='data:image/png;base64,iVBORw0KGgo") == 6);  // 3 pairs x 2
  // No script, no network, the hostile provenance text neutralised.
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("http://") == html.find("http://www.w3.org/2000/svg"));
  CHECK(html.find("https://") == std::string::npos);
  CHECK_THAT(
      html, Catch::Contains("&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &#39;q&#39;"));
  CHECK_THAT(html, Catch::Contains("<title>sample &amp; &lt;comparison&gt;</title>"));
  // One table row per metric, each with its verdict class.
  CHECK(occurrences(html, "<tr class='pass'>") + occurrences(html, "<tr class='fail'>") +
            occurrences(html, "<tr class='not-judged'>") ==
        c.metrics.size() + c.vision_error.size());
  CHECK_THAT(html, Catch::Contains("angle_left_difference_deg"));
  // Every number column with its unit: the drained angle's u (0.4 deg each side, in
  // quadrature 0.5657 deg) and its tolerance.
  CHECK_THAT(html, Catch::Contains("<td class='num'>0.5657 deg</td>"));
  CHECK_THAT(html, Catch::Contains("<td class='num'>\u2264 2 deg</td>"));
  CHECK_THAT(html, Catch::Contains("mu_r"));
  CHECK_THAT(html, Catch::Contains(std::string(64, 'a')));  // the input hash
}

TEST_CASE("the sample comparison's metrics follow its inputs", "[compare][report]") {
  const Comparison c = test::sampleComparison();
  auto metric = [&](const std::string& key) -> const Metric& {
    for (const Metric& m : c.metrics)
      if (m.key == key) return m;
    FAIL("no metric " << key);
    throw;
  };
  CHECK(metric("angle_left_difference_deg").value * metric("angle_left_difference_deg").scale ==
        Approx(1.0).margin(0.02));
  CHECK(metric("angle_right_difference_deg").value * metric("angle_right_difference_deg").scale ==
        Approx(1.5).margin(0.02));
  CHECK(metric("angle_right_difference_deg").verdict == Verdict::pass);
  CHECK(metric("bulk_density_error_rel").value == Approx(-20.0 / 1520));
  CHECK(metric("mass_flow_rate_error_rel").value == Approx(-0.04).margin(0.005));
  CHECK(metric("drained_angle_difference_deg").value * 180 / 3.14159265358979 ==
        Approx(1.0).margin(1e-6));
  REQUIRE(c.force);
  CHECK(std::abs(c.force->shift) < 1e-3);  // both gates at t = 0
  CHECK(c.force->chosen != "");
  CHECK(c.images.size() == 3);
  CHECK(c.images[1].mismatch == Approx(0).margin(1e-12));  // release frames line up
  CHECK_FALSE(c.vision_error.empty());
}

TEST_CASE("metrics.json and the report are written and the index links them", "[compare][report]") {
  const Comparison c = test::sampleComparison();
  writeMetricsJson(c, out("metrics.json"));
  writeReport(c, out("report.html"));
  const nlohmann::json j = nlohmann::json::parse(slurp(out("metrics.json")));
  CHECK(j["schema"] == kMetricsSchema);
  CHECK(j["schema_version"] == 2);
  CHECK(j["metrics"].size() == c.metrics.size());
  REQUIRE(j["metric_order"].size() == c.metrics.size());
  CHECK(j["metric_order"][0] == c.metrics[0].key);
  CHECK(j["metrics"]["profile_rmse_mm"]["unit"] == "mm");
  CHECK(j["metrics"]["bulk_density_error_rel"]["value"].get<double>() ==
        Approx(-100.0 * 20 / 1520));
  CHECK(j["metrics"]["bulk_density_error_rel"]["experiment"] == 1520.0);
  CHECK(j["tolerances"]["angle_deg"].get<double>() == Approx(2.0));
  CHECK(j["alignment"]["force_time"]["estimates"].size() == 3);
  CHECK(j["experiment"]["source"] == test::kHostileText);
  CHECK(j["simulation_rendered"]["label"] == "simulation (rendered)");
  CHECK(j["vision_method_error"].size() == c.vision_error.size());
  CHECK(j["passed"] == c.passed());
  CHECK(slurp(out("report.html")) == reportHtml(c));  // the file is the report, whole
  std::vector<ReportEntry> entries{reportEntry(c, "run <1>/report.html"), reportEntry(c, "b.html")};
  entries[1].failed = 2;
  writeIndex(entries, "Index & co", out("index.html"));
  const std::string index = slurp(out("index.html"));
  CHECK(occurrences(index, "<a href=") == 2);
  CHECK_THAT(index, Catch::Contains("href='run &lt;1&gt;/report.html'"));
  CHECK_THAT(index, Catch::Contains("<tr class='fail'>"));
}

TEST_CASE("a force signal too short to align is a warning and the rest is compared",
          "[compare][report]") {
  Comparison c = test::sampleComparison();
  Observables e = c.experiment;
  e.hopper->force_time = TimeSeries{"force_time", "N", {0, 1, 2}, {0, 1, 2}};
  const Comparison d = compareObservables(e, c.simulation);
  CHECK_FALSE(d.force);
  bool warned = false;
  for (const std::string& w : d.warnings) warned |= w.find("force_time not compared") == 0;
  CHECK(warned);
  CHECK(d.metrics.size() == c.metrics.size() - 1);  // all but the force NRMSE
  CHECK_THAT(reportHtml(d), !Catch::Contains("id='plot-force'"));
}

TEST_CASE("an image that is not a PNG is refused with its file", "[compare][report]") {
  Comparison c = test::sampleComparison();
  c.images[0].simulation.png.clear();
  c.images[0].simulation.path = out("missing_frame.png");
  try {
    reportHtml(c);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.location().file == out("missing_frame.png"));
  }
  std::ofstream(out("not_a_png.png")) << "GIF89a";
  c.images[0].simulation.path = out("not_a_png.png");
  CHECK_THROWS_WITH(reportHtml(c), Catch::Contains("not a PNG"));
  c.images[0].simulation.path.clear();
  c.images[0].simulation.png = test::trianglePng(8, 8, 4);
  CHECK_NOTHROW(reportHtml(c));
}
