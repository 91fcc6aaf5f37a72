// `graintwin ingest EXPERIMENT_DIR -o record.h5` and `graintwin inspect FILE.h5`.
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "graintwin/ingest/experiment.h"
#include "graintwin/ingest/record.h"

namespace graintwin::app {

namespace {

struct IngestOptions {
  std::string experiment_dir;  // folder with manifest.toml
  std::string output;          // record path (.h5)
  bool quiet = false;          // no summary on stdout
};

}  // namespace

void addIngestCommands(CLI::App& app) {
  auto options = std::make_shared<IngestOptions>();
  auto* ingest = app.add_subcommand(
      "ingest",
      "Turn a lab recording (manifest.toml, load-cell CSV, frames) into one validated "
      "HDF5 experiment record");
  ingest
      ->add_option("EXPERIMENT_DIR", options->experiment_dir,
                   "experiment folder holding manifest.toml (docs/manifest.md)")
      ->required();
  ingest->add_option("-o,--output", options->output, "record to write (docs/record-schema.md)")
      ->required();
  ingest->add_flag("--quiet", options->quiet, "print nothing on success");
  ingest->callback([options] {
    const ingest::ExperimentRecord record =
        ingest::ingestExperiment(options->experiment_dir, options->output);
    if (options->quiet) return;
    std::cout << "wrote " << options->output << "\n" << ingest::describeRecord(record);
  });

  auto file = std::make_shared<std::string>();
  auto* inspect = app.add_subcommand(
      "inspect",
      "Summarise an experiment record (rig, material, signals, events, observables, "
      "provenance), or the observables of another graintwin HDF5 file such as result.h5");
  inspect->add_option("FILE", *file, "record written by graintwin ingest, or a result.h5")
      ->required();
  inspect->callback([file] { std::cout << ingest::inspectFile(*file); });
}

}  // namespace graintwin::app
