#include "ingest_bench.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <ostream>
#include <random>
#include <vector>

#include "graintwin/core/error.h"
#include "graintwin/ingest/load_cell_csv.h"

namespace graintwin::bench {

namespace {

// Rows "t,f\n" with t in s (6 decimals) and f in N (5 decimals), like a 1 kHz logger.
std::uint64_t writeCsv(const std::string& path, std::uint64_t target_bytes) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw Error("cannot write " + path, GT_CODE_LOCATION);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0, 0.05);
  std::vector<char> block;
  block.reserve(1 << 22);
  const char header[] = "# benchmark\ntime (s),force (N)\n";
  block.insert(block.end(), header, header + sizeof header - 1);
  std::uint64_t written = 0;
  char text[64];
  for (std::uint64_t i = 0; written + block.size() < target_bytes; ++i) {
    const double t = static_cast<double>(i) * 1e-3;
    const double f = 3.2 + 0.25 * 9.80665 * std::fmod(t, 10.0) + noise(rng);
    auto r = std::to_chars(text, text + 32, t, std::chars_format::fixed, 6);
    *r.ptr++ = ',';
    r = std::to_chars(r.ptr, text + 64, f, std::chars_format::fixed, 5);
    *r.ptr++ = '\n';
    block.insert(block.end(), text, r.ptr);
    if (block.size() > (1 << 22) - 64) {
      written += std::fwrite(block.data(), 1, block.size(), file.get());
      block.clear();
    }
  }
  written += std::fwrite(block.data(), 1, block.size(), file.get());
  return written;
}

}  // namespace

IngestBenchResult runIngestBench(const std::string& path, std::uint64_t target_bytes,
                                 std::ostream& out) {
  IngestBenchResult result;
  result.bytes = writeCsv(path, target_bytes);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const ingest::LoadCellTable table = ingest::readLoadCellCsv(path);
  const std::clock_t cpu_stop = std::clock();
  const auto stop = std::chrono::steady_clock::now();
  result.cpu_seconds = static_cast<double>(cpu_stop - cpu_start) / CLOCKS_PER_SEC;
  std::remove(path.c_str());
  result.rows = table.reading_raw.size();
  result.seconds = std::chrono::duration<double>(stop - start).count();
  result.megabytes_per_second = static_cast<double>(result.bytes) / 1e6 / result.seconds;
  out << "ingest CSV benchmark: " << result.bytes / 1e6 << " MB, " << result.rows << " rows, "
      << result.seconds << " s wall, " << result.megabytes_per_second << " MB/s (one thread); "
      << result.cpu_seconds << " s CPU, "
      << static_cast<double>(result.bytes) / 1e6 / result.cpu_seconds << " MB/s of CPU time\n";
  return result;
}

}  // namespace graintwin::bench
