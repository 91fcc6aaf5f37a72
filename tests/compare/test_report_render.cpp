// The HTML report rendered by headless Chromium (Debian's `chromium`): it must load with no
// console errors, its SVG plots must be laid out with lines in them, its images decoded, and a
// screenshot is kept in report_artefacts/ of the build tree. Exit codes for CTest: 0 pass,
// 1 fail, 77 skip (chromium not installed; SKIP_RETURN_CODE).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "graintwin/compare/report_html.h"
#include "report_fixture.h"

namespace fs = std::filesystem;
using namespace graintwin::compare;

namespace {

constexpr int kSkip = 77;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string findChromium() {
  if (const char* env = std::getenv("GRAINTWIN_CHROMIUM")) return env;
  for (const char* name : {"chromium", "chromium-browser"}) {
    const std::string cmd = std::string("command -v ") + name + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return name;
  }
  return "";
}

// Runs chromium headless on `page` with `mode` (e.g. "--dump-dom"); stdout to `out`, stderr to
// `log`. Returns the exit status.
int runChromium(const std::string& chromium, const fs::path& dir, const std::string& mode,
                const fs::path& page, const fs::path& out, const fs::path& log) {
  const std::string cmd = "timeout 120 " + chromium +
                          " --headless --disable-gpu --no-sandbox --no-first-run"
                          " --disable-extensions --disable-background-networking"
                          " --enable-logging=stderr --v=0 --virtual-time-budget=5000"
                          " --window-size=1280,4200 --user-data-dir='" +
                          (dir / "chromium-profile").string() + "' " + mode + " 'file://" +
                          fs::absolute(page).string() + "' > '" + out.string() + "' 2> '" +
                          log.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// Console messages in Chromium's log: lines with ":CONSOLE" (any level).
std::string consoleLines(const std::string& log) {
  std::istringstream in(log);
  std::string line, found;
  while (std::getline(in, line))
    if (line.find(":CONSOLE") != std::string::npos) found += line + "\n";
  return found;
}

// The report with a probe: an error listener first in <head>, and on load a summary of what
// was rendered written into the DOM (the report itself has no script).
std::string withProbe(std::string html) {
  const std::string listener =
      "<script>window.__errors=[];window.addEventListener('error',function(e){"
      "window.__errors.push(String(e.message||(e.target&&e.target.tagName)));},true);</script>";
  const std::string probe = R"(<script>window.addEventListener('load', function () {
  var svgs = document.querySelectorAll('svg.plot'), laid = 0;
  svgs.forEach(function (s) { var b = s.getBBox(); if (b.width > 100 && b.height > 100) laid++; });
  var lines = document.querySelectorAll('svg.plot polyline.series').length;
  var bands = 0;
  document.querySelectorAll('svg.plot polygon.band').forEach(function (b) {
    var r = b.getBBox(); if (r.width > 50 && r.height > 5) bands++; });
  var imgs = Array.prototype.slice.call(document.images);
  var decoded = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  var r = document.createElement('pre'); r.id = 'probe-result';
  r.textContent = 'svg=' + svgs.length + ' laid=' + laid + ' lines=' + lines +
      ' bands=' + bands + ' img=' +
      imgs.length + ' decoded=' + decoded + ' errors=' + window.__errors.length;
  document.body.appendChild(r);
});</script>)";
  html.insert(html.find("<head>") + 6, listener);
  html.insert(html.rfind("</body>"), probe);
  return html;
}

bool check(bool ok, const std::string& what) {
  std::cout << (ok ? "ok:   " : "FAIL: ") << what << "\n";
  return ok;
}

// The probe's summary line of `page` rendered by chromium ("(no probe result)" when missing).
std::string probeResult(const std::string& chromium, const fs::path& dir, const std::string& name,
                        int& rc) {
  std::ofstream(dir / (name + "_probe.html")) << withProbe(slurp(dir / (name + ".html")));
  rc = runChromium(chromium, dir, "--dump-dom", dir / (name + "_probe.html"),
                   dir / (name + "_probe_dom.html"), dir / ("chromium-" + name + "-probe.log"));
  const std::string dom = slurp(dir / (name + "_probe_dom.html"));
  const size_t at = dom.find("<pre id=\"probe-result\">");
  return at == std::string::npos ? "(no probe result)"
                                 : dom.substr(at + 23, dom.find("</pre>", at) - at - 23);
}

}  // namespace

int main() {
  const std::string chromium = findChromium();
  if (chromium.empty()) {
    std::cout << "SKIPPED: chromium not installed (Debian package 'chromium'; "
                 "scripts/setup.sh installs it); the report was not rendered\n";
    return kSkip;
  }
  const fs::path dir = GRAINTWIN_COMPARE_TEST_DIR;
  fs::create_directories(dir);
  const Comparison c = test::sampleComparison();
  writeReport(c, (dir / "report.html").string());

  bool ok = true;
  // 1. The report as written: no console messages at all, the DOM has the plots.
  int rc = runChromium(chromium, dir, "--dump-dom", dir / "report.html", dir / "dom.html",
                       dir / "chromium-report.log");
  ok &= check(rc == 0, "chromium --dump-dom report.html exits 0 (got " + std::to_string(rc) + ")");
  const std::string dom = slurp(dir / "dom.html");
  ok &= check(dom.find("id=\"plot-profile\"") != std::string::npos &&
                  dom.find("id=\"plot-force\"") != std::string::npos,
              "the rendered DOM holds the profile and force plots");
  const std::string console = consoleLines(slurp(dir / "chromium-report.log"));
  ok &= check(console.empty(), "no console messages" + (console.empty() ? "" : ":\n" + console));

  // 2. The probe: plots laid out with their lines, images decoded, no errors.
  const std::string result = probeResult(chromium, dir, "report", rc);
  // Plots: profile, its difference, force, its difference. Lines: profile (experiment,
  // simulation, rendered simulation), force (two), one per difference.
  const std::string want =
      "svg=4 laid=4 lines=7 bands=0 img=" + std::to_string(2 * c.images.size()) +
      " decoded=" + std::to_string(2 * c.images.size()) + " errors=0";
  ok &= check(rc == 0 && result == want, "probe: '" + result + "', expected '" + want + "'");

  // 2b. Against three simulation replicates: the profile and force plots carry the replicates'
  // min-max band, laid out (a polygon wider than 50 px and taller than 5 px), and the metrics
  // table the spread columns with their units.
  const Comparison rc3 = test::sampleReplicateComparison();
  writeReport(rc3, (dir / "report_replicates.html").string());
  const std::string replicates = probeResult(chromium, dir, "report_replicates", rc);
  const std::string want3 =
      "svg=4 laid=4 lines=6 bands=2 img=" + std::to_string(2 * rc3.images.size()) +
      " decoded=" + std::to_string(2 * rc3.images.size()) + " errors=0";
  ok &= check(rc == 0 && replicates == want3,
              "replicates probe: '" + replicates + "', expected '" + want3 + "'");
  const std::string html3 = slurp(dir / "report_replicates.html");
  ok &= check(html3.find("simulation spread s") != std::string::npos &&
                  html3.find(" deg (N = 3)") != std::string::npos &&
                  html3.find("min-max of 3 replicates") != std::string::npos &&
                  html3.find("the simulation's scatter (3 replicates)") != std::string::npos,
              "the replicates' report shows the spread column (unit, N) and names the band");

  // 3. The index page over reports: renders, links them, no console messages.
  writeIndex({reportEntry(c, "report.html"), reportEntry(c, "report_probe.html")}, "Reports",
             (dir / "index.html").string());
  rc = runChromium(chromium, dir, "--dump-dom", dir / "index.html", dir / "index_dom.html",
                   dir / "chromium-index.log");
  const std::string index_dom = slurp(dir / "index_dom.html");
  const std::string index_console = consoleLines(slurp(dir / "chromium-index.log"));
  ok &= check(rc == 0 && index_dom.find("<a href=\"report.html\">") != std::string::npos &&
                  index_console.empty(),
              "index.html renders with its links and no console messages" + index_console);

  // 4. A screenshot, kept as the test's artefact.
  const fs::path shot = fs::absolute(dir / "report.png");
  fs::remove(shot);
  rc = runChromium(chromium, dir, "--screenshot='" + shot.string() + "'", dir / "report.html",
                   dir / "screenshot.out", dir / "chromium-screenshot.log");
  const std::string png = fs::exists(shot) ? slurp(shot) : "";
  ok &=
      check(rc == 0 && png.size() > 10000 && png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0,
            "screenshot " + shot.string() + " written (" + std::to_string(png.size()) + " bytes)");
  std::error_code ignored;
  fs::remove_all(dir / "chromium-profile", ignored);  // browser state, not an artefact
  return ok ? 0 : 1;
}
