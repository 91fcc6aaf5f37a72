#include "graintwin/calibrate/campaign_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/rigs/rig_file.h"

namespace graintwin::calibrate {

namespace {

namespace fs = std::filesystem;

InputLocation at(const std::string& where, const std::string& key) {
  return InputLocation{where, 0, 0, key};
}

double parseBound(const std::string& text, const std::string& where, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    GT_INPUT_ERROR(at(where, "--param"),
                   "the " + what + " bound '" + text + "' is not a finite number");
  return v;
}

std::string absolute(const std::string& path, const fs::path& base) {
  const fs::path p(path);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

}  // namespace

ParameterRange parseParameterArgument(const std::string& text, const std::string& where) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    GT_INPUT_ERROR(at(where, "--param"),
                   "'" + text + "' is not KEY=LO:HI or KEY=LO:HI:log (e.g. "
                                "particle_particle.rolling_friction=0.01:0.4)");
  ParameterRange p;
  p.key = text.substr(0, eq);
  p.where = where;
  std::vector<std::string> parts;
  std::stringstream rest(text.substr(eq + 1));
  for (std::string part; std::getline(rest, part, ':');) parts.push_back(part);
  if (parts.size() < 2 || parts.size() > 3)
    GT_INPUT_ERROR(at(where, "--param"), "'" + text + "': expected LO:HI or LO:HI:log after '='");
  p.lo = parseBound(parts[0], where, "lower");
  p.hi = parseBound(parts[1], where, "upper");
  if (parts.size() == 3) {
    if (parts[2] != "log" && parts[2] != "linear")
      GT_INPUT_ERROR(at(where, "--param"),
                     "'" + text + "': the scale is 'log' or 'linear', not '" + parts[2] + "'");
    p.log = parts[2] == "log";
  }
  return p;
}

CampaignSpec loadCampaignFile(const std::string& path) {
  const ConfigTable root = ConfigTable::fromFile(path);
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  CampaignSpec s;
  s.source = path;
  const ConfigTable c = root.table("campaign");
  if (c.choice("mode", "calibrate", {"calibrate", "sensitivity"}) == "sensitivity")
    s.mode = CampaignMode::sensitivity;
  for (const auto& r : c.strings("recordings")) s.recordings.push_back(absolute(r, base));
  s.material = absolute(c.string("material"), base);
  if (c.contains("fixed")) s.fixed = c.strings("fixed");
  if (c.contains("rig")) s.rig = absolute(c.string("rig"), base);
  if (c.contains("rigs_dir")) s.rigs_dir = absolute(c.string("rigs_dir"), base);
  if (c.contains("tolerances")) s.tolerances = absolute(c.string("tolerances"), base);
  s.budget = static_cast<int>(c.integer("budget", s.budget, Range::closed(1, 100000)));
  s.start_runs = static_cast<int>(c.integer("start_runs", 0, Range::closed(0, 100000)));
  s.replicates = static_cast<int>(c.integer("replicates", s.replicates, Range::closed(0, 1000)));
  s.jobs = static_cast<int>(c.integer("jobs", 0, Range::closed(0, 1024)));
  s.threads = static_cast<int>(c.integer("threads", 0, Range::closed(0, 1024)));
  s.batch = static_cast<int>(c.integer("batch", 0, Range::closed(0, 1024)));
  s.seed = static_cast<std::uint64_t>(c.integer("seed", 1, Range::closed(0, 1e15)));
  for (const ConfigTable& t : root.tables("parameter")) {
    ParameterRange p;
    const InputLocation where = t.locate();
    p.where = where.file + ":" + std::to_string(where.line);
    p.key = t.string("key");
    p.lo = t.number("min", Range::any());
    p.hi = t.number("max", Range::any());
    p.log = t.choice("scale", "linear", {"linear", "log"}) == "log";
    s.parameters.push_back(p);
  }
  root.finish();
  return s;
}

void checkCampaignSpec(const CampaignSpec& s) {
  const std::string src = s.source.empty() ? "command line" : s.source;
  if (s.recordings.empty())
    GT_INPUT_ERROR(at(src, "recordings"), "no recording to calibrate against");
  if (s.parameters.empty())
    GT_INPUT_ERROR(at(src, "--param"),
                   "no free parameter: give --param KEY=LO:HI (or [[parameter]] in the file)");
  std::set<std::string> keys;
  for (const auto& p : s.parameters) {
    const std::string key = sim::rigs::expandKeyAlias(p.key);
    if (key.find('.') == std::string::npos)
      GT_INPUT_ERROR(at(p.where, p.key),
                     "give the dotted key (e.g. particle_particle." + p.key +
                         ") or a short name (mu_s, mu_r, cor, cohesion_j_m3, e_pa)");
    if (!keys.insert(key).second)
      GT_INPUT_ERROR(at(p.where, p.key), "the parameter is given twice (as " + key + ")");
    if (!std::isfinite(p.lo) || !std::isfinite(p.hi) || !(p.lo < p.hi))
      GT_INPUT_ERROR(at(p.where, p.key), "the range must be finite with min < max (got " +
                                             std::to_string(p.lo) + ":" + std::to_string(p.hi) +
                                             ")");
    if (p.log && p.lo <= 0)
      GT_INPUT_ERROR(at(p.where, p.key), "a log range needs min > 0");
    for (const auto& f : s.fixed)
      if (sim::rigs::expandKeyAlias(f.substr(0, f.find('='))) == key)
        GT_INPUT_ERROR(at(p.where, p.key), "is both calibrated and fixed by --set " + f);
  }
  if (s.parameters.size() > 16)
    GT_INPUT_ERROR(at(src, "--param"), "at most 16 free parameters (the Sobol' design's "
                                       "dimensions), found " +
                                           std::to_string(s.parameters.size()));
  if (s.start_runs == 1)
    GT_INPUT_ERROR(at(src, "--start-runs"), "the start design needs at least 2 runs");
  if (s.seed > 1000000000000000ull)
    GT_INPUT_ERROR(at(src, "--seed"), "expected a seed from 0 to 1e15");
  const int per_run = simulationsPerRun(s);
  if (s.mode == CampaignMode::sensitivity) {
    if (s.replicates < 2)
      GT_INPUT_ERROR(at(src, "--replicates"),
                     "a sensitivity study needs at least 2 seeds per point (the scatter its "
                     "intervals are made of), got " + std::to_string(s.replicates));
    const int study = sensitivityPoints(s) * s.replicates * per_run;
    if (s.budget < study)
      GT_INPUT_ERROR(at(src, "--budget"),
                     "a sensitivity study of " + std::to_string(s.parameters.size()) +
                         " parameters runs " + std::to_string(sensitivityPoints(s)) +
                         " points x " + std::to_string(s.replicates) + " seeds x " +
                         std::to_string(per_run) + " recordings = " + std::to_string(study) +
                         " simulations; raise --budget to at least that or lower --replicates");
    return;
  }
  const int needed = (startRunsFor(s) + std::max(s.replicates, 0)) * per_run;
  if (s.budget < needed)
    GT_INPUT_ERROR(at(src, "--budget"),
                   "a budget of " + std::to_string(s.budget) + " simulations does not hold the " +
                       std::to_string(startRunsFor(s)) + " start runs and " +
                       std::to_string(s.replicates) + " replicates x " + std::to_string(per_run) +
                       " recordings (" + std::to_string(needed) +
                       " simulations); raise --budget or lower --start-runs/--replicates");
}

int sensitivityPoints(const CampaignSpec& s) {
  return 1 + 2 * static_cast<int>(s.parameters.size());
}

int startRunsFor(const CampaignSpec& s) {
  if (s.start_runs > 0) return s.start_runs;
  // The Calibrator's default: a power of two keeps the scrambled Sobol' points balanced.
  int n = 4;
  while (n < 3 * static_cast<int>(s.parameters.size()) + 1) n *= 2;
  return n;
}

std::string campaignFingerprint(const CampaignSpec& s) {
  std::ostringstream f;
  f.precision(17);
  f << "graintwin calibrate v1\nmaterial " << s.material << "\n";
  // Only a sensitivity study says its mode: calibration stores written before keep resuming.
  if (s.mode == CampaignMode::sensitivity) f << "mode sensitivity\n";
  for (const auto& r : s.recordings) f << "recording " << r << "\n";
  for (const auto& p : s.parameters)
    f << "parameter " << p.key << " " << p.lo << " " << p.hi << (p.log ? " log" : " linear")
      << "\n";
  for (const auto& x : s.fixed) f << "fixed " << x << "\n";
  f << "rig " << s.rig << "\nrigs_dir " << s.rigs_dir << "\ntolerances " << s.tolerances
    << "\nbudget " << s.budget << "\nstart_runs " << startRunsFor(s) << "\nreplicates "
    << s.replicates << "\nseed " << s.seed << "\n";
  return f.str();
}

}  // namespace graintwin::calibrate

namespace graintwin::calibrate {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string quotedList(const std::vector<std::string>& v) {
  std::string out = "[";
  for (size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + quoted(v[k]);
  return out + "]";
}

}  // namespace

std::string campaignFileText(const CampaignSpec& s) {
  std::ostringstream f;
  f.precision(17);
  f << "# graintwin calibrate campaign (docs/calibrate.md); `graintwin calibrate --resume` reads "
       "it\n[campaign]\nmode = "
    << (s.mode == CampaignMode::sensitivity ? "\"sensitivity\"" : "\"calibrate\"")
    << "\nrecordings = "
    << quotedList(s.recordings) << "\nmaterial = " << quoted(s.material)
    << "\nfixed = " << quotedList(s.fixed) << "\nbudget = " << s.budget
    << "\nstart_runs = " << s.start_runs << "\nreplicates = " << s.replicates
    << "\njobs = " << s.jobs << "\nthreads = " << s.threads << "\nbatch = " << s.batch
    << "\nseed = " << s.seed << "\n";
  if (!s.rig.empty()) f << "rig = " << quoted(s.rig) << "\n";
  if (!s.rigs_dir.empty()) f << "rigs_dir = " << quoted(s.rigs_dir) << "\n";
  if (!s.tolerances.empty()) f << "tolerances = " << quoted(s.tolerances) << "\n";
  for (const auto& p : s.parameters)
    f << "\n[[parameter]]\nkey = " << quoted(p.key) << "\nmin = " << p.lo << "\nmax = " << p.hi
      << "\nscale = \"" << (p.log ? "log" : "linear") << "\"\n";
  return f.str();
}

}  // namespace graintwin::calibrate
