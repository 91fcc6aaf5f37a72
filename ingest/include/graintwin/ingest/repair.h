// What the reader does with each kind of defect in a recording, and the log of what it did.
// The default for every defect is to refuse the file; the manifest may allow a repair, and
// every repair made is listed in the record.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace graintwin::ingest {

enum class MissingValueRepair { error, drop, interpolate };  // NaN, empty, "NA" cells
enum class DuplicateTimeRepair { error, drop, average };     // time equal to the previous row's
enum class BackwardTimeRepair { error, drop, sort };         // time before the previous row's
enum class MalformedRowRepair { error, drop };               // wrong field count, not a number

struct RepairPolicy {
  MissingValueRepair missing_value = MissingValueRepair::error;
  DuplicateTimeRepair duplicate_time = DuplicateTimeRepair::error;
  BackwardTimeRepair backward_time = BackwardTimeRepair::error;
  MalformedRowRepair malformed_row = MalformedRowRepair::error;
};

// The names used in the manifest ("error", "drop", ...).
std::vector<std::string> missingValueRepairNames();
std::vector<std::string> duplicateTimeRepairNames();
std::vector<std::string> backwardTimeRepairNames();
std::vector<std::string> malformedRowRepairNames();
MissingValueRepair missingValueRepairFromName(const std::string& name);
DuplicateTimeRepair duplicateTimeRepairFromName(const std::string& name);
BackwardTimeRepair backwardTimeRepairFromName(const std::string& name);
MalformedRowRepair malformedRowRepairFromName(const std::string& name);

struct Repair {
  std::string kind;    // e.g. "duplicate_time_dropped"
  long long line = 0;  // 1-based line in the input file; 0 when not tied to one line
  std::string detail;  // what was found and what was done
};

// Counts every repair by kind; keeps the first `max_listed` in full.
class RepairLog {
 public:
  explicit RepairLog(size_t max_listed = 200) : max_listed_(max_listed) {}
  void add(std::string kind, long long line, std::string detail);
  const std::vector<Repair>& listed() const { return listed_; }
  const std::map<std::string, size_t>& counts() const { return counts_; }
  size_t total() const { return total_; }
  bool empty() const { return total_ == 0; }
  // One line per listed repair ("line 12: duplicate_time_dropped: ...") plus a line per kind
  // whose repairs were not all listed.
  std::vector<std::string> describe() const;

 private:
  size_t max_listed_;
  size_t total_ = 0;
  std::vector<Repair> listed_;
  std::map<std::string, size_t> counts_;
};

}  // namespace graintwin::ingest
