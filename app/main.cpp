// graintwin: digital twin of granular bench tests. Exit codes: 0 success, 2 bad input,
// 1 other failure.
#include <iostream>

#include "commands.h"
#include "graintwin/core/error.h"
#include "startup_restart.h"

int main(int argc, char** argv) {
  if (graintwin::app::commandSimulates(argc, argv))
    graintwin::app::restartWithStartupSettings(argv);
  CLI::App app{"graintwin: a digital twin of granular-material bench tests (DEM + vision)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("graintwin ") + GRAINTWIN_VERSION);
  graintwin::app::addSimCommand(app);
  graintwin::app::addCorSearchCommand(app);
  graintwin::app::addBenchCommand(app);
  graintwin::app::addCohesionCommand(app);
  graintwin::app::addIngestCommands(app);
  graintwin::app::addVisionCommands(app);
  graintwin::app::addTwinCommands(app);
  graintwin::app::addCalibrateCommand(app);
  graintwin::app::addDiagnoseCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const graintwin::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const graintwin::Error& e) {
    std::cerr << "error: " << e.what() << " [" << e.codeLocation().file << ":"
              << e.codeLocation().line << "]\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
