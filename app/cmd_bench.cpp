#include <algorithm>
#include <iostream>

#include "bench_cases.h"
#include "commands.h"
#include "vision_bench.h"

namespace graintwin::app {

void addBenchCommand(CLI::App& app) {
  auto options = std::make_shared<bench::BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "Time the DEM engine on standard cases and print one line per case and thread count");
  std::string names;
  for (const auto& n : bench::benchCaseNames()) names += (names.empty() ? "" : ", ") + n;
  names += ", vision (per-frame ms of each vision path and the start-up time; app/vision_bench.h)";
  cmd->add_option("--case", options->cases, "cases to run: " + names)->capture_default_str();
  cmd->add_option("--threads", options->threads, "thread counts to time")->capture_default_str();
  cmd->add_option("--steps", options->steps, "timed steps per run")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--settled-cache", options->settled_cache,
                  "directory keeping settled beds (checkpoints) so later runs skip the settling");
  cmd->add_flag("!--quiet", options->verbose, "no progress on stderr");
  cmd->callback([options] {
    bench::BenchOptions engine = *options;
    auto& cases = engine.cases;
    const bool vision = std::erase(cases, std::string("vision")) > 0;
    if (vision) runVisionBench(std::cout);
    if (!cases.empty()) bench::runBench(engine, std::cout);
  });
}

}  // namespace graintwin::app
