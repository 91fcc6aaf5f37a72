// bench_csv [MEGABYTES] [PATH]: generate a CSV (default 1000 MB in /tmp), read it, print MB/s.
#include <cstdlib>
#include <iostream>
#include <string>

#include "ingest_bench.h"

int main(int argc, char** argv) {
  const double megabytes = argc > 1 ? std::atof(argv[1]) : 1000.0;
  const std::string path = argc > 2 ? argv[2] : "/tmp/graintwin-bench-csv.csv";
  if (!(megabytes > 0)) {
    std::cerr << "usage: bench_csv [MEGABYTES > 0] [PATH]\n";
    return 2;
  }
  try {
    graintwin::bench::runIngestBench(path, static_cast<std::uint64_t>(megabytes * 1e6), std::cout);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
