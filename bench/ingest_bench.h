// Load-cell CSV throughput benchmark (a figure, not a test).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace graintwin::bench {

struct IngestBenchResult {
  std::uint64_t bytes = 0;          // size of the generated CSV
  std::uint64_t rows = 0;           // data rows read
  double seconds = 0;               // s, wall time of readLoadCellCsv
  double cpu_seconds = 0;           // s, CPU time of this process during readLoadCellCsv
  double megabytes_per_second = 0;  // bytes / 1e6 / seconds
};

// Writes a CSV of about `target_bytes` (time s, force N, 1 kHz hopper-like signal) to `path`,
// reads it with the ingest CSV reader on one thread, prints the figures to `out`, deletes the
// file and returns the figures.
IngestBenchResult runIngestBench(const std::string& path, std::uint64_t target_bytes,
                                 std::ostream& out);

}  // namespace graintwin::bench
