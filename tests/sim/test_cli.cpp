// The graintwin binary's sim command end to end: exit codes 0 and 2, and a clean stop on SIGINT.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "output_test_util.h"

using namespace graintwin;
using graintwin::test::runGraintwin;

TEST_CASE("graintwin sim runs a config and exits 0", "[sim][cli]") {
  const std::string dir = test::scratchDir("cli-ok");
  test::writeFile(dir + "/tiny.toml", test::tinyConfigToml());
  const int rc = runGraintwin("sim '" + dir + "/tiny.toml' -o '" + dir + "/out' --threads 1 " +
                                  "--set simulation.end_time_s=0.002",
                              dir + "/log.txt");
  INFO(test::readFile(dir + "/log.txt"));
  REQUIRE(rc == 0);
  for (const char* file : {"result.h5", "walls.csv", "summary.json", "vtk/particles.pvd"})
    CHECK(std::filesystem::exists(dir + "/out/" + file));
  const auto summary = nlohmann::json::parse(test::readFile(dir + "/out/summary.json"));
  CHECK(summary["particles"] == 27);
  CHECK(summary["steps"] == 200);
  CHECK(summary["threads"] == 1);
  CHECK(summary["snapshots"] == 3);
}

TEST_CASE("graintwin sim exits 2 on a bad config, naming file and line", "[sim][cli]") {
  const std::string dir = test::scratchDir("cli-bad");
  std::string text = test::tinyConfigToml();
  text.replace(text.find("restitution = 0.5\n"), 18, "restitution = 0\n");
  test::writeFile(dir + "/bad.toml", text);
  CHECK(runGraintwin("sim '" + dir + "/bad.toml' -o '" + dir + "/out'", dir + "/log.txt") == 2);
  const std::string log = test::readFile(dir + "/log.txt");
  CHECK_THAT(log, Catch::Contains("bad.toml:") && Catch::Contains("restitution") &&
                      Catch::Contains("(0, 1]"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/result.h5"));

  CHECK(runGraintwin("sim '" + dir + "/missing.toml' -o '" + dir + "/out'", dir + "/log2.txt") ==
        2);
  CHECK(runGraintwin("sim '" + dir + "/bad.toml' --set simulation.nokey=1 -o '" + dir + "/out'",
                     dir + "/log3.txt") == 2);
  CHECK(runGraintwin("sim", dir + "/log4.txt") == 2);  // no config, no -o
}

TEST_CASE("a blow-up exits 1 with the message and leaves no result.h5", "[sim][cli]") {
  const std::string dir = test::scratchDir("cli-blowup");
  test::writeFile(dir + "/tiny.toml", test::tinyConfigToml());
  // Free fall exceeds 5 mm/s after about 50 steps: a "too fast" blow-up.
  const int rc = runGraintwin(
      "sim '" + dir + "/tiny.toml' -o '" + dir + "/out' " + "--set simulation.max_speed_m_s=0.005",
      dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 1);
  CHECK_THAT(log, Catch::Contains("error: ") && Catch::Contains("step"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/result.h5"));
  CHECK(test::filesContaining(dir + "/out", ".tmp.").empty());
  const auto summary = nlohmann::json::parse(test::readFile(dir + "/out/summary.json"));
  CHECK(summary["stop_reason"] == "error");
  CHECK(summary["completed"] == false);
  CHECK_THAT(summary["message"].get<std::string>(), Catch::Contains("step"));
}

TEST_CASE("startGraintwin passes its arguments verbatim and logs stderr only", "[sim][cli]") {
  const std::string dir = test::scratchDir("cli-start");
  // No shell in between: a space and a quote stay part of the one argument.
  const std::string missing = dir + "/it's missing.toml";
  const pid_t pid = test::startGraintwin({"sim", missing, "-o", dir + "/out"}, dir + "/log.txt");
  REQUIRE(pid > 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK_THAT(log, Catch::Contains("it's missing.toml"));

  // stdout (where --help goes) is not in the log.
  const pid_t help = test::startGraintwin({"--help"}, dir + "/help.txt");
  REQUIRE(help > 0);
  REQUIRE(waitpid(help, &status, 0) == help);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  CHECK(test::readFile(dir + "/help.txt").empty());
}

TEST_CASE("SIGINT stops graintwin sim cleanly with complete outputs", "[sim][cli]") {
  const std::string dir = test::scratchDir("cli-interrupt");
  test::writeFile(dir + "/long.toml", test::tinyConfigToml(1000.0));
  const std::string out = dir + "/out";
  const pid_t pid = test::startGraintwin({"sim", dir + "/long.toml", "-o", out, "--threads", "1"},
                                         dir + "/log.txt");
  REQUIRE(pid >= 0);
  // Wait for the first snapshot (the loop is about to run), then a little longer.
  for (int k = 0; k < 600 && !std::filesystem::exists(out + "/vtk/particles.pvd"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK_THAT(log, Catch::Contains("interrupted by SIGINT at t = "));
  const auto summary = nlohmann::json::parse(test::readFile(out + "/summary.json"));
  CHECK(summary["stop_reason"] == "interrupted");
  CHECK(summary["completed"] == false);
  CHECK(summary["steps"].get<long>() > 0);
  test::H5File f(out + "/result.h5");
  CHECK(f.id >= 0);
  CHECK(test::filesContaining(out, ".tmp.").empty());
}

TEST_CASE("graintwin sim deletes the grains that fall out once the floor is removed",
          "[sim][cli][deletion]") {
  // The tiny scene's floor taken away at 2 ms: its 27 spheres fall out of the domain's bottom
  // (10 mm below) within 0.1 s, are deleted, and the run completes with none left.
  const std::string dir = test::scratchDir("cli-deletion");
  std::string text = test::tinyConfigToml(0.1);
  text = test::replacedOnce(text, "threads = 1\n", "threads = 1\nleaving_domain = \"delete\"\n");
  text += "remove_at_s = 0.002\n";
  test::writeFile(dir + "/tiny.toml", text);
  const int rc = runGraintwin("sim '" + dir + "/tiny.toml' -o '" + dir + "/out'", dir + "/log.txt");
  INFO(test::readFile(dir + "/log.txt"));
  REQUIRE(rc == 0);
  const auto summary = nlohmann::json::parse(test::readFile(dir + "/out/summary.json"));
  CHECK(summary["completed"] == true);
  CHECK(summary["particles"] == 0);
  CHECK(summary["walls"]["floor"]["removed"] == true);
  const auto& deleted = summary["deleted"];
  CHECK(deleted["particles"] == 27);
  CHECK(deleted["clumps"] == 0);
  CHECK(deleted["by_cause"]["domain"]["particles"] == 27);
  const double mass = 1430 * 4.0 / 3.0 * M_PI * std::pow(0.0025, 3);
  CHECK(deleted["mass_kg"].get<double>() == Approx(27 * mass).epsilon(1e-12));
}
