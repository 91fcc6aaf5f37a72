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
  var imgs = Array.prototype.slice.call(document.images);
  var decoded = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  var r = document.createElement('pre'); r.id = 'probe-result';
  r.textContent = 'svg=' + svgs.length + ' laid=' + laid + ' lines=' + lines + ' img=' +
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
  std::ofstream(dir / "report_probe.html") << withProbe(slurp(dir / "report.html"));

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
  rc = runChromium(chromium, dir, "--dump-dom", dir / "report_probe.html", dir / "probe_dom.html",
                   dir / "chromium-probe.log");
  const std::string probe_dom = slurp(dir / "probe_dom.html");
  const size_t at = probe_dom.find("<pre id=\"probe-result\">");
  const std::string result =
      at == std::string::npos ? "(no probe result)"
                              : probe_dom.substr(at + 23, probe_dom.find("</pre>", at) - at - 23);
  // Plots: profile, its difference, force, its difference. Lines: profile (experiment,
  // simulation, rendered simulation), force (two), one per difference.
  const std::string want = "svg=4 laid=4 lines=7 img=" + std::to_string(2 * c.images.size()) +
                           " decoded=" + std::to_string(2 * c.images.size()) + " errors=0";
  ok &= check(rc == 0 && result == want, "probe: '" + result + "', expected '" + want + "'");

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
