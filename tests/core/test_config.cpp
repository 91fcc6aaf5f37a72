#include <catch2/catch.hpp>

#include "graintwin/core/config.h"

using namespace graintwin;

namespace {
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("config reads numbers, strings, vectors and nested tables", "[core][config]") {
  auto cfg = ConfigTable::fromString(R"(
name = "box"
[time]
dt_s = 1e-5
steps = 200
[[wall]]
normal = [0, 0, 1]
)", "run.toml");
  CHECK(cfg.string("name") == "box");
  auto time = cfg.table("time");
  CHECK(time.number("dt_s", Range::positive()) == Approx(1e-5));
  CHECK(time.integer("steps", Range::positive()) == 200);
  CHECK(time.number("end_s", 2.0, Range::positive()) == 2.0);
  auto walls = cfg.tables("wall");
  REQUIRE(walls.size() == 1);
  CHECK(walls[0].vec3("normal") == Vec3{0, 0, 1});
  CHECK(walls[0].path() == "wall[0]");
  CHECK_NOTHROW(cfg.finish());
}

TEST_CASE("config errors name file, line, key and the valid range", "[core][config]") {
  auto cfg = ConfigTable::fromString("a = 1\n[m]\ncor = 1.5\nmu = -0.1\n", "mat.toml");
  auto m = cfg.table("m");
  const std::string cor = messageOf([&] { m.number("cor", Range::leftOpen(0, 1)); });
  CHECK(cor == "mat.toml:3:7: 'm.cor': value 1.5 is out of range; valid range (0, 1]");
  const std::string mu = messageOf([&] { m.number("mu", Range::nonNegative()); });
  CHECK(mu.find("mat.toml:4") == 0);
  CHECK(mu.find("valid range [0, inf)") != std::string::npos);
  const std::string missing = messageOf([&] { m.number("radius", Range::positive()); });
  CHECK(missing.find("'m.radius': required key is missing") != std::string::npos);
  const std::string type = messageOf([&] { cfg.string("a"); });
  CHECK(type == "mat.toml:1:5: 'a': expected a string, found an integer");
}

TEST_CASE("config refuses unknown keys anywhere it visited", "[core][config]") {
  auto cfg = ConfigTable::fromString("[m]\ncor = 0.5\ncorr = 0.5\n", "mat.toml");
  auto m = cfg.table("m");
  m.number("cor", Range::leftOpen(0, 1));
  const std::string msg = messageOf([&] { cfg.finish(); });
  CHECK(msg == "mat.toml:3:8: 'm.corr': unknown key; valid keys here: cor");
  // An unknown table at the root is caught at the root.
  auto cfg2 = ConfigTable::fromString("[matrial]\nx = 1\n", "f.toml");
  cfg2.optionalTable("material");
  CHECK(messageOf([&] { cfg2.finish(); }).find("'matrial': unknown key") != std::string::npos);
}

TEST_CASE("config choice lists the allowed values", "[core][config]") {
  auto cfg = ConfigTable::fromString("rolling = \"cdtt\"\n", "m.toml");
  const std::string msg = messageOf([&] { cfg.choice("rolling", "edem", {"edem", "cdt", "epsd"}); });
  CHECK(msg == "m.toml:1:11: 'rolling': unknown value 'cdtt'; expected one of 'edem', 'cdt', 'epsd'");
}

TEST_CASE("config reports TOML syntax errors with line and column", "[core][config]") {
  const std::string msg = messageOf([] { ConfigTable::fromString("a = 1\nb = = 2\n", "bad.toml"); });
  CHECK(msg.find("bad.toml:2:") == 0);
  CHECK(msg.find("invalid TOML") != std::string::npos);
  const std::string nofile = messageOf([] { ConfigTable::fromFile("/nonexistent/x.toml"); });
  CHECK(nofile.find("/nonexistent/x.toml: cannot read the file") == 0);
}

TEST_CASE("config --set overrides find bare keys and refuse unknown ones", "[core][config]") {
  const std::string path = "override-test.toml";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("[material]\nmu_r = 0.1\n[rig]\nfill_height_mm = 150\n", f);
    std::fclose(f);
  }
  auto cfg = ConfigTable::fromFile(path, {"mu_r=0.05", "rig.fill_height_mm=120"});
  CHECK(cfg.table("material").number("mu_r", Range::any()) == Approx(0.05));
  CHECK(cfg.table("rig").number("fill_height_mm", Range::any()) == Approx(120));
  CHECK(messageOf([&] { ConfigTable::fromFile(path, {"mu_q=1"}); }).find("no key 'mu_q'") !=
        std::string::npos);
  CHECK(messageOf([&] { ConfigTable::fromFile(path, {"mu_r"}); }).find("expected key=value") !=
        std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("a bad --set value is blamed on the --set argument, not on the file", "[core][config]") {
  const std::string path = "override-value-test.toml";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("[fill]\nheight_mm = 150\ncorner = [1, 2, 3]\n", f);
    std::fclose(f);
  }
  const auto read = [&](const std::string& assignment) {
    return messageOf([&] {
      const auto cfg = ConfigTable::fromFile(path, {assignment});
      cfg.table("fill").number("height_mm", Range::positive());
      cfg.table("fill").vec3("corner", Range::positive());
    });
  };
  // Not a TOML value: taken as a string, which the reader refuses.
  CHECK(read("fill.height_mm=tall") ==
        "--set fill.height_mm=tall (overriding " + path +
            "): 'fill.height_mm': expected a number, found a string");
  // Named as given (a bare key), with the key it found.
  CHECK(read("height_mm=-5") == "--set height_mm=-5 (overriding " + path +
                                    "): 'fill.height_mm': value -5 is out of range; valid "
                                    "range (0, inf)");
  CHECK(read("fill.corner=[1, -2, 3]").find("--set fill.corner=[1, -2, 3] (overriding ") == 0);
  // A value of the file itself keeps its line.
  CHECK(messageOf([&] {
          ConfigTable::fromFile(path).table("fill").number("height_mm", Range::closed(0, 1));
        }).find(path + ":2:") == 0);
  // A good value reads as before; a string value that needs quoting in TOML too.
  CHECK(ConfigTable::fromFile(path, {"fill.height_mm=120"}).table("fill").number(
            "height_mm", Range::positive()) == Approx(120));
  CHECK(ConfigTable::fromFile(path, {"fill.name=a \"b\" c"}).table("fill").string("name") ==
        "a \"b\" c");
  std::remove(path.c_str());
}
