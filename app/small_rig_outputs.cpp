#include "small_rig_outputs.h"

#include <iostream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/sim/output/csv_writer.h"

namespace graintwin::app {

using namespace sim;

void writeSmallRigOutputs(const SmallRigRun& r) {
  const RigRunOptions& o = *r.options;
  printInputWarnings(r.sources->warnings);
  r.recorder->offer(*r.state, true);
  RunSummary run = summarize(*r.state, r.wall_time, RunStop::end_time, r.recorder->stored().size());
  run.config_file = o.rig;
  run.message = r.message;
  writeWallsCsv(o.output + "/walls.csv", r.state->wallForces());
  const rigs::RigSources& src = *r.sources;
  writeRigResult(o.output, *r.definition, src.rig_path,
                 src.rig_text + "\n# --material " + src.material_path + "\n" + src.material_text,
                 *r.state, *r.recorder, run,
                 [&](const std::string& path) { rigs::writeObservablesH5(path, *r.observables); });
  nlohmann::json j = toJson(run);
  j["kind"] = r.kind;
  j["rig_file"] = src.rig_path;
  j["material_file"] = src.material_path;
  j["rig"] = r.rig_name;
  j["material"] = r.material_name;
  j["overrides"] = src.overrides;
  const nlohmann::json observables = rigs::observablesJson(*r.observables);
  for (const auto& [key, value] : observables.items()) j[key] = value;
  addInputWarnings(j, src.warnings);
  writeFileAtomically(o.output + "/summary.json", j.dump(2) + "\n");
  std::cerr << r.rig_name << ": " << r.message << "\n";
  std::cout << r.rig_name << " / " << r.material_name << ":\n"
            << rigs::observablesText(*r.observables);
}

}  // namespace graintwin::app
