#include <iostream>

#include "bench_cases.h"
#include "commands.h"

namespace graintwin::app {

void addBenchCommand(CLI::App& app) {
  auto options = std::make_shared<bench::BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "Time the DEM engine on standard cases and print one line per case and thread count");
  cmd->add_option("--case", options->cases, "cases to run (settle10k, settle100k)")->capture_default_str();
  cmd->add_option("--threads", options->threads, "thread counts to time")->capture_default_str();
  cmd->add_option("--steps", options->steps, "timed steps per run")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_flag("!--quiet", options->verbose, "no progress on stderr");
  cmd->callback([options] { bench::runBench(*options, std::cout); });
}

}  // namespace graintwin::app
