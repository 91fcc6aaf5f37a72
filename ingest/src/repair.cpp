#include "graintwin/ingest/repair.h"

#include "graintwin/core/error.h"

namespace graintwin::ingest {

namespace {

template <typename E>
E fromName(const std::string& name, const std::vector<std::string>& names) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<E>(i);
  throw Error("unknown repair '" + name + "'", GT_CODE_LOCATION);
}

}  // namespace

std::vector<std::string> missingValueRepairNames() {
  return {"error", "drop", "interpolate"};
}
std::vector<std::string> duplicateTimeRepairNames() {
  return {"error", "drop", "average"};
}
std::vector<std::string> backwardTimeRepairNames() {
  return {"error", "drop", "sort"};
}
std::vector<std::string> malformedRowRepairNames() {
  return {"error", "drop"};
}

MissingValueRepair missingValueRepairFromName(const std::string& name) {
  return fromName<MissingValueRepair>(name, missingValueRepairNames());
}
DuplicateTimeRepair duplicateTimeRepairFromName(const std::string& name) {
  return fromName<DuplicateTimeRepair>(name, duplicateTimeRepairNames());
}
BackwardTimeRepair backwardTimeRepairFromName(const std::string& name) {
  return fromName<BackwardTimeRepair>(name, backwardTimeRepairNames());
}
MalformedRowRepair malformedRowRepairFromName(const std::string& name) {
  return fromName<MalformedRowRepair>(name, malformedRowRepairNames());
}

void RepairLog::add(std::string kind, long long line, std::string detail) {
  ++total_;
  ++counts_[kind];
  if (listed_.size() < max_listed_) listed_.push_back({std::move(kind), line, std::move(detail)});
}

std::vector<std::string> RepairLog::describe() const {
  std::vector<std::string> out;
  std::map<std::string, size_t> shown;
  for (const auto& r : listed_) {
    out.push_back((r.line > 0 ? "line " + std::to_string(r.line) + ": " : std::string()) + r.kind +
                  ": " + r.detail);
    ++shown[r.kind];
  }
  for (const auto& [kind, count] : counts_)
    if (shown[kind] < count)
      out.push_back(kind + ": " + std::to_string(count - shown[kind]) + " more not listed (" +
                    std::to_string(count) + " in all)");
  return out;
}

}  // namespace graintwin::ingest
