// graintwin sim on the inputs of test_input_guards.cpp, end to end: exit code 2 with the file,
// line or path, no hang (each run under `timeout`), complete or abandoned outputs, and Ctrl-C
// during the setup ending the program.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "output_test_util.h"

using namespace graintwin;

namespace {

// Runs graintwin with `args` under `timeout` (a hang fails as exit code 124), output to `log`.
int runBounded(const std::string& args, const std::string& log, int seconds = 60,
               const std::string& prefix = "") {
  const std::string command = prefix + "timeout -k 5 " + std::to_string(seconds) + " '" +
                              GRAINTWIN_BINARY + "' " + args + " > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

const std::string kRun = " --threads 1 --no-vtk --set simulation.end_time_s=0.001";

}  // namespace

TEST_CASE("graintwin sim exits 2 on a size window without probability instead of hanging",
          "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-window");
  std::string text = test::tinyConfigToml();
  text.replace(text.find("[fill.size]\nradius_m = 0.0025\n"), 30,
               "[fill.size]\ndistribution = \"lognormal\"\nmedian_radius_m = 0.01\nsigma = 0.01\n"
               "min_radius_m = 0.002\nmax_radius_m = 0.0025\n");
  test::writeFile(dir + "/lognormal.toml", text);
  const int rc =
      runBounded("sim " + quoted(dir + "/lognormal.toml") + " -o " + quoted(dir + "/out") + kRun,
                 dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains("lognormal.toml:" + std::to_string(test::lineContaining(
                                                          text, "distribution = \"lognormal\""))) &&
                      Catch::Contains("probability"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST_CASE("a rig whose material's size window holds no probability exits 2", "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-rig-window");
  std::string material = test::readFile(std::string(GRAINTWIN_SOURCE_DIR) +
                                        "/datasets/materials/washed-coal-dry.toml");
  const std::string from = "mean_radius_m = 0.625e-3";
  REQUIRE(material.find(from) != std::string::npos);
  material.replace(material.find(from), from.size(), "mean_radius_m = 2e-3");
  test::writeFile(dir + "/material.toml", material);
  const int rc = runBounded(
      "sim " + quoted(std::string(GRAINTWIN_SOURCE_DIR) + "/datasets/rigs/slump-small.toml") +
          " --material " + quoted(dir + "/material.toml") + " -o " + quoted(dir + "/out") +
          " --threads 1 --no-vtk",
      dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains("material.toml:") && Catch::Contains("probability"));
}

TEST_CASE("graintwin sim exits 2 on a snapshot interval below dt instead of hanging",
          "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-snapshot");
  const std::string text = test::tinyConfigToml();
  test::writeFile(dir + "/tiny.toml", text);
  const int rc = runBounded("sim " + quoted(dir + "/tiny.toml") + " -o " + quoted(dir + "/out") +
                                kRun + " --set simulation.snapshot_interval_s=1e-15",
                            dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains("snapshot_interval_s") && Catch::Contains("dt_s"));
}

TEST_CASE("a pour that does not fit mid-run exits 2 naming its line and abandons the outputs",
          "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-pour");
  const std::string out = dir + "/out";
  test::writeFile(dir + "/good.toml", test::tinyConfigToml());
  REQUIRE(runBounded("sim " + quoted(dir + "/good.toml") + " -o " + quoted(out) + kRun,
                     dir + "/log0.txt") == 0);
  REQUIRE(nlohmann::json::parse(test::readFile(out + "/summary.json"))["completed"] == true);

  const std::string text = test::tinyConfigToml() +
                           "\n[[pour]]\nmaterial = \"coal\"\ncount = 1000\nstart_s = 0.0005\n"
                           "rate_per_s = 0\nregion_min_m = [-0.02, -0.02, 0.05]\n"
                           "region_max_m = [0.02, 0.02, 0.06]\n[pour.size]\nradius_m = 0.0025\n";
  test::writeFile(dir + "/pour.toml", text);
  const int rc = runBounded("sim " + quoted(dir + "/pour.toml") + " -o " + quoted(out) + kRun,
                            dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains("pour.toml:" +
                                  std::to_string(test::lineContaining(text, "count = 1000"))) &&
                      Catch::Contains("pour[0].count") && Catch::Contains("could place only"));
  // The earlier run's summary no longer vouches for the folder.
  const auto summary = nlohmann::json::parse(test::readFile(out + "/summary.json"));
  CHECK(summary["completed"] == false);
  CHECK(summary["stop_reason"] == "error");
  CHECK_THAT(summary["message"].get<std::string>(), Catch::Contains("could place only"));
  CHECK(test::filesContaining(out, ".tmp.").empty());
}

TEST_CASE("a pour at a rate that finds no room ends the run with a warning and its figures",
          "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-pour-rate");
  const std::string out = dir + "/out";
  // 300 particles at the first event into a box that holds a few dozen.
  const std::string text = test::tinyConfigToml() +
                           "\n[[pour]]\nmaterial = \"coal\"\ncount = 300\nrate_per_s = 60000\n"
                           "region_min_m = [-0.01, -0.01, 0.06]\n"
                           "region_max_m = [0.01, 0.01, 0.065]\n[pour.size]\nradius_m = 0.0025\n";
  test::writeFile(dir + "/pour.toml", text);
  const int rc = runBounded("sim " + quoted(dir + "/pour.toml") + " -o " + quoted(out) + kRun,
                            dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 0);
  const auto summary = nlohmann::json::parse(test::readFile(out + "/summary.json"));
  CHECK(summary["completed"] == true);
  REQUIRE(summary["pours"].size() == 1);
  const auto& pour = summary["pours"][0];
  const size_t placed = pour["placed"].get<size_t>();
  CHECK(placed > 0);
  CHECK(placed < 300);
  CHECK(placed + 27 == summary["particles"].get<size_t>());  // the fill's 27 and the poured
  CHECK(pour["requested"] == 300);
  CHECK(pour["complete"] == false);
  CHECK(pour["shortfall"] == "no_room");
  const std::string warning =
      "warning: pour[0]: placed " + std::to_string(placed) + " of 300 particles: no room";
  CHECK_THAT(log, Catch::Contains(warning) && Catch::Contains("after 60 attempts"));
  CHECK(log.find(warning) == log.rfind(warning));  // one line
}

TEST_CASE("a sphere outside the domain exits 2 naming the key, not as a blow-up",
          "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-sphere");
  const std::string text = test::tinyConfigToml() +
                           "\n[[sphere]]\nmaterial = \"coal\"\nposition_m = [0.5, 0.0, 0.05]\n"
                           "radius_m = 0.0025\n";
  test::writeFile(dir + "/sphere.toml", text);
  const int rc =
      runBounded("sim " + quoted(dir + "/sphere.toml") + " -o " + quoted(dir + "/out") + kRun,
                 dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains("sphere.toml:" + std::to_string(test::lineContaining(
                                                       text, "position_m = [0.5"))) &&
                      Catch::Contains("sphere[0].position_m"));
  CHECK_THAT(log, !Catch::Contains("blew up"));
}

TEST_CASE("sim: --set keys with a bad index exit 2 naming the argument", "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-set");
  test::writeFile(dir + "/tiny.toml", test::tinyConfigToml());
  for (const std::string key :
       {"simulation.a[x]", "simulation.a[]", "simulation.a[99999999999999999999]"}) {
    INFO(key);
    const int rc = runBounded("sim " + quoted(dir + "/tiny.toml") + " -o " + quoted(dir + "/out") +
                                  kRun + " --set " + quoted(key + "=1"),
                              dir + "/log.txt");
    const std::string log = test::readFile(dir + "/log.txt");
    INFO(log);
    CHECK(rc == 2);
    CHECK_THAT(log, Catch::Contains(key));
  }
}

TEST_CASE("a fill count of a billion exits 2 (sites checked first), without the memory",
          "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-huge");
  std::string text = test::tinyConfigToml();
  text.replace(text.find("count = 27"), 10, "count = 1000000000");
  test::writeFile(dir + "/huge.toml", text);
  const int rc =
      runBounded("sim " + quoted(dir + "/huge.toml") + " -o " + quoted(dir + "/out") + kRun,
                 dir + "/log.txt", 60, "ulimit -v 4000000; ");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains("huge.toml:" + std::to_string(test::lineContaining(
                                                     text, "count = 1000000000"))) &&
                      Catch::Contains("lattice sites"));
}

TEST_CASE("-o naming a file, and a checkpoint that is a directory, exit 2 naming the path",
          "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-paths");
  test::writeFile(dir + "/tiny.toml", test::tinyConfigToml());
  test::writeFile(dir + "/afile", "not a folder\n");
  int rc = runBounded("sim " + quoted(dir + "/tiny.toml") + " -o " + quoted(dir + "/afile") + kRun,
                      dir + "/log.txt");
  std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains(dir + "/afile") && Catch::Contains("not a directory"));
  CHECK_THAT(log, !Catch::Contains("sim: 27 particles"));  // refused before the scene is built
  CHECK(test::readFile(dir + "/afile") == "not a folder\n");

  std::filesystem::create_directories(dir + "/out/checkpoint.bin/inside");
  rc = runBounded(
      "sim " + quoted(dir + "/tiny.toml") + " -o " + quoted(dir + "/out") + kRun + " --resume",
      dir + "/log2.txt");
  log = test::readFile(dir + "/log2.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains(dir + "/out/checkpoint.bin") && Catch::Contains("--resume"));
  CHECK_THAT(log, !Catch::Contains("underflow"));
}

TEST_CASE("the warnings of a mesh file are printed", "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-stl");
  test::writeFile(dir + "/plate.stl",
                  "solid plate\n"
                  "facet normal 0 0 1\nouter loop\nvertex -40 -40 0\nvertex 40 -40 0\n"
                  "vertex 40 40 0\nendloop\nendfacet\n"
                  "facet normal 0 0 1\nouter loop\nvertex -40 -40 0\nvertex 40 40 0\n"
                  "vertex -40 40 0\nendloop\nendfacet\n"
                  "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 10 0 0\n"
                  "vertex 20 0 0\nendloop\nendfacet\n"
                  "endsolid plate\n");
  test::writeFile(dir + "/mesh.toml", test::tinyConfigToml() +
                                          "\n[[mesh]]\nname = \"plate\"\nmaterial = \"steel\"\n"
                                          "file = \"plate.stl\"\nunits = \"mm\"\n");
  const int rc = runBounded(
      "sim " + quoted(dir + "/mesh.toml") + " -o " + quoted(dir + "/out") + kRun, dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 0);
  CHECK_THAT(log, Catch::Contains("warning: ") && Catch::Contains("plate.stl") &&
                      Catch::Contains("degenerate"));
}

TEST_CASE("Ctrl-C during a long setup ends graintwin sim at once", "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-setup-int");
  // Clump shapes of 4 x 4 x 4 spheres with gaps between them: integrating their mass
  // properties tests every sphere at most of the 160^3 grid points, seconds in all.
  std::string text = test::tinyConfigToml(1000.0);
  for (int s = 0; s < 12; ++s) {
    text += "\n[[shape]]\nname = \"lattice" + std::to_string(s) + "\"\n";
    for (int m = 0; m < 64; ++m)
      text += "[[shape.sphere]]\ncenter_m = [" + std::to_string(2.5 * (m % 4)) + ", " +
              std::to_string(2.5 * (m / 4 % 4)) + ", " + std::to_string(2.5 * (m / 16)) +
              "]\nradius_m = 1.0\n";
  }
  test::writeFile(dir + "/slow.toml", text);
  const std::string out = dir + "/out";
  const pid_t pid = test::startGraintwin(
      {"sim", dir + "/slow.toml", "-o", out, "--threads", "1", "--no-vtk"}, dir + "/log.txt");
  REQUIRE(pid >= 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, SIGINT);
  int status = 0;
  // Wait at most 60 s, then kill it (a regression fails instead of hanging).
  pid_t done = 0;
  for (int k = 0; k < 600 && (done = waitpid(pid, &status, WNOHANG)) == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  INFO(test::readFile(dir + "/log.txt"));
  INFO("ended " << waited << " s after SIGINT");
  REQUIRE(done == pid);
  CHECK(WIFSIGNALED(status));
  CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGINT));
  CHECK(waited < 2.0);
  CHECK_FALSE(std::filesystem::exists(out + "/result.h5"));
}

TEST_CASE("graintwin sim --no-vtk writes no vtk/ and does not say it did", "[sim][cli][guards]") {
  const std::string dir = test::scratchDir("cli-guards-no-snapshot-files");
  test::writeFile(dir + "/tiny.toml", test::tinyConfigToml());
  const int rc =
      runBounded("sim " + quoted(dir + "/tiny.toml") + " -o " + quoted(dir + "/out") + kRun,
                 dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 0);
  CHECK_THAT(log, Catch::Contains("sim: wrote ") && Catch::Contains("summary.json"));
  CHECK_THAT(log, !Catch::Contains("vtk"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/vtk"));
}
