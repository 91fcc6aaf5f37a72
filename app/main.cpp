// graintwin: digital twin of granular bench tests. Exit codes: 0 success, 2 bad input,
// 1 other failure.
#include <unistd.h>

#include <iostream>

#include "commands.h"
#include "graintwin/core/error.h"
#include "huge_page_heap.h"
#include "openmp_wait_policy.h"

int main(int argc, char** argv) {
  // Settings the runtime libraries read before main(): when one was added to the environment,
  // the program starts again with it, once (each setting is left alone once present).
  const bool spin_changed = graintwin::app::applyOpenMpWaitPolicy();
  const bool heap_changed = graintwin::app::requestHugePageHeap();
  if (spin_changed || heap_changed) execv("/proc/self/exe", argv);
  // Still here after an exec: it failed (no /proc); the run goes on without the settings.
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
