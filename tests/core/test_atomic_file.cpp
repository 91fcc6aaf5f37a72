#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/state_hash.h"

using namespace graintwin;

TEST_CASE("atomic file appears only on commit", "[core][io]") {
  const std::string path = "atomic-test.txt";
  std::filesystem::remove(path);
  {
    AtomicFile f(path);
    std::ofstream(f.tempPath()) << "partial";
    CHECK_FALSE(std::filesystem::exists(path));
  }  // destroyed without commit: temp removed, target never appears
  CHECK_FALSE(std::filesystem::exists(path));
  writeFileAtomically(path, "done");
  std::ifstream in(path);
  std::string s;
  in >> s;
  CHECK(s == "done");
  std::filesystem::remove(path);
}

TEST_CASE("state hash is FNV-1a 64", "[core]") {
  StateHash h;
  h.addBytes("a", 1);
  CHECK(h.value() == 0xaf63dc4c8601ec8cull);  // published FNV-1a 64 test vector for "a"
}
