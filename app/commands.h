// Sub-commands of the graintwin program. Each adds itself to the CLI11 app; its callback
// throws graintwin::InputError for bad input (exit 2) and graintwin::Error otherwise (exit 1).
#pragma once

#include <CLI/CLI.hpp>

namespace graintwin::app {

void addSimCommand(CLI::App& app);
// graintwin cor-search RIG --material MATERIAL [--target E] -o OUTDIR (docs/rigs.md)
void addCorSearchCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addCohesionCommand(CLI::App& app);
// graintwin ingest EXPERIMENT_DIR -o record.h5, graintwin inspect FILE.h5
void addIngestCommands(CLI::App& app);
// graintwin vision profile|video|drum|hopper (docs/vision.md)
void addVisionCommands(CLI::App& app);
// graintwin twin RECORDING -o REPORT_DIR, graintwin make-synthetic (docs/twin.md)
void addTwinCommands(CLI::App& app);
// graintwin calibrate RECORDING... --material M --param KEY=LO:HI -o CALIB_DIR (docs/calibrate.md)
void addCalibrateCommand(CLI::App& app);
void addDiagnoseCommand(CLI::App& app);

}  // namespace graintwin::app
