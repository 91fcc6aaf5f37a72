#include "graintwin/calibrate/campaign_store.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"

namespace graintwin::calibrate {

namespace {

using nlohmann::json;

constexpr const char* kSchema = "graintwin-campaign";
constexpr int kSchemaVersion = 1;

template <class E>
E enumFrom(const std::string& name, const std::vector<std::pair<E, const char*>>& table,
           const std::string& path, const std::string& key) {
  for (const auto& [e, n] : table)
    if (name == n) return e;
  GT_INPUT_ERROR((InputLocation{path, 0, 0, key}), "unknown value '" + name + "'");
}

const std::vector<std::pair<RunStatus, const char*>> kStatus{
    {RunStatus::pending, "pending"}, {RunStatus::done, "done"}, {RunStatus::failed, "failed"}};
const std::vector<std::pair<RunPurpose, const char*>> kPurpose{
    {RunPurpose::start, "start"},
    {RunPurpose::proposal, "proposal"},
    {RunPurpose::replicate, "replicate"}};

json toJson(const RecordingResult& r) {
  json values = json::object();
  for (const auto& [key, v] : r.values)
    values[key] = {{"simulation", v.simulation},
                   {"experiment", v.experiment},
                   {"uncertainty", v.uncertainty},
                   {"unit", v.unit}};
  return {{"recording", r.recording}, {"wall_time_s", r.wall_time}, {"observables", values}};
}

json toJson(const CampaignRun& r) {
  json results = json::array();
  for (const auto& x : r.results) results.push_back(toJson(x));
  return {{"id", r.id},
          {"batch", r.batch},
          {"purpose", runPurposeName(r.purpose)},
          {"unit", r.unit},
          {"values", r.values},
          {"seed", r.seed},
          {"status", runStatusName(r.status)},
          {"message", r.message},
          {"results", results}};
}

CampaignRun runFrom(const json& j, const std::string& path) {
  CampaignRun r;
  r.id = j.at("id").get<int>();
  r.batch = j.at("batch").get<int>();
  r.purpose = enumFrom(j.at("purpose").get<std::string>(), kPurpose, path, "runs.purpose");
  r.unit = j.at("unit").get<std::vector<double>>();
  r.values = j.at("values").get<std::vector<double>>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.status = enumFrom(j.at("status").get<std::string>(), kStatus, path, "runs.status");
  r.message = j.at("message").get<std::string>();
  for (const auto& x : j.at("results")) {
    RecordingResult rr;
    rr.recording = x.at("recording").get<std::string>();
    rr.wall_time = x.at("wall_time_s").get<double>();
    for (const auto& [key, v] : x.at("observables").items())
      rr.values[key] = {v.at("simulation").get<double>(), v.at("experiment").get<double>(),
                        v.at("uncertainty").get<double>(), v.at("unit").get<std::string>()};
    r.results.push_back(rr);
  }
  return r;
}

// The first line where two fingerprints differ, for the refusal message.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string la, lb;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(x, la));
    const bool gb = static_cast<bool>(std::getline(y, lb));
    if (!ga && !gb) return "";
    if (!ga) la = "(nothing)";
    if (!gb) lb = "(nothing)";
    if (la != lb) return "the store has '" + la + "', this command '" + lb + "'";
  }
}

}  // namespace

const char* runStatusName(RunStatus s) {
  for (const auto& [e, n] : kStatus)
    if (e == s) return n;
  return "?";
}

const char* runPurposeName(RunPurpose p) {
  for (const auto& [e, n] : kPurpose)
    if (e == p) return n;
  return "?";
}

CampaignStore::CampaignStore(std::string path, std::string fingerprint, int batch)
    : path_(std::move(path)), fingerprint_(std::move(fingerprint)), batch_(batch) {}

CampaignStore CampaignStore::load(const std::string& path, const std::string& fingerprint) {
  std::ifstream in(path);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "cannot read the campaign store");
  json j;
  try {
    j = json::parse(in);
    if (j.at("schema").get<std::string>() != kSchema ||
        j.at("schema_version").get<int>() != kSchemaVersion)
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "schema"}),
                     "not a graintwin campaign store of version " + std::to_string(kSchemaVersion));
    const std::string stored = j.at("fingerprint").get<std::string>();
    if (!fingerprint.empty() && stored != fingerprint)
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "fingerprint"}),
                     "belongs to another campaign: " + firstDifference(stored, fingerprint));
    CampaignStore s(path, stored, j.at("batch").get<int>());
    for (const auto& r : j.at("runs")) s.runs_.push_back(runFrom(r, path));
    s.end_reason_ = j.value("end_reason", "");
    return s;
  } catch (const json::exception& e) {
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   std::string("damaged campaign store: ") + e.what());
  }
}

void CampaignStore::propose(const std::vector<CampaignRun>& runs) {
  for (const auto& r : runs) runs_.push_back(r);
  write();
}

void CampaignStore::finish(const CampaignRun& run) {
  GT_ASSERT(run.id >= 0 && static_cast<size_t>(run.id) < runs_.size());
  runs_[static_cast<size_t>(run.id)] = run;
  write();
}

void CampaignStore::close(const std::string& reason) {
  end_reason_ = reason;
  write();
}

std::vector<CampaignRun> CampaignStore::pending() const {
  std::vector<CampaignRun> out;
  for (const auto& r : runs_)
    if (r.status == RunStatus::pending) out.push_back(r);
  return out;
}

int CampaignStore::nextBatch() const { return runs_.empty() ? 0 : runs_.back().batch + 1; }

void CampaignStore::write() const {
  json runs = json::array();
  for (const auto& r : runs_) runs.push_back(toJson(r));
  json j = {{"schema", kSchema},     {"schema_version", kSchemaVersion},
            {"fingerprint", fingerprint_}, {"batch", batch_},
            {"runs", runs},          {"end_reason", end_reason_}};
  writeFileAtomically(path_, j.dump(1) + "\n");
}

}  // namespace graintwin::calibrate
