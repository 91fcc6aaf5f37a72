// Output writers: result.h5 read back bit for bit, VTK parsed back, CSV, summary.json, and
// atomicity (an interrupted write leaves nothing at the target name).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "graintwin/core/error.h"
#include "graintwin/sim/mesh/mesh_generators.h"
#include "graintwin/sim/output/csv_writer.h"
#include "graintwin/sim/output/def_json.h"
#include "graintwin/sim/output/number_format.h"
#include "graintwin/sim/output/result_writer.h"
#include "graintwin/sim/output/run_outputs.h"
#include "graintwin/sim/output/vtk_writer.h"
#include "graintwin/sim/output/wall_mesh.h"
#include "output_test_util.h"

using namespace graintwin;
using namespace graintwin::sim;
using graintwin::test::H5File;
using graintwin::test::readDataset;

namespace {

// A snapshot with awkward values: subnormals, negative zero, the largest double.
Snapshot oddSnapshot(size_t n) {
  Snapshot s;
  s.time = 0.123456789012345678;
  for (size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i);
    s.id.push_back(static_cast<std::int64_t>(1000 + 7 * i));
    s.position.push_back({std::sin(k) * 1e-3, -0.0, 1.0 / 3.0 + k});
    s.velocity.push_back({std::numeric_limits<double>::denorm_min() * (k + 1), 1e300, -k});
    s.omega.push_back({std::cos(k), std::numeric_limits<double>::max(), 2.5e-7 * k});
    s.radius.push_back(0.0025 + 1e-9 * k);
    s.material.push_back(static_cast<std::int32_t>(i % 3));
  }
  return s;
}

template <class T>
bool sameBits(const std::vector<T>& a, const void* b, size_t bytes) {
  return a.size() * sizeof(T) == bytes && std::memcmp(a.data(), b, bytes) == 0;
}

// Minimal XML check: tags balanced and properly nested; returns the first problem or "".
std::string xmlProblem(const std::string& text) {
  std::vector<std::string> stack;
  size_t p = 0;
  while ((p = text.find('<', p)) != std::string::npos) {
    if (text.compare(p, 4, "<!--") == 0) {
      const size_t end = text.find("-->", p);
      if (end == std::string::npos) return "unterminated comment";
      p = end + 3;
      continue;
    }
    const size_t end = text.find('>', p);
    if (end == std::string::npos) return "unterminated tag";
    std::string tag = text.substr(p + 1, end - p - 1);
    p = end + 1;
    if (tag.empty() || tag[0] == '?') continue;
    const bool closing = tag[0] == '/', empty = tag.back() == '/';
    std::string name = tag.substr(closing ? 1 : 0);
    name = name.substr(0, name.find_first_of(" \t\n/"));
    if (closing) {
      if (stack.empty() || stack.back() != name) return "unbalanced </" + name + ">";
      stack.pop_back();
    } else if (!empty) {
      stack.push_back(name);
    }
  }
  return stack.empty() ? "" : "unclosed <" + stack.back() + ">";
}

std::string attributeOf(const std::string& text, const std::string& name, size_t from = 0) {
  const size_t p = text.find(name + "=\"", from);
  if (p == std::string::npos) return "";
  const size_t start = p + name.size() + 2;
  return text.substr(start, text.find('"', start) - start);
}

std::string unbase64(const std::string& text) {
  static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : text) {
    const size_t v = alphabet.find(c);
    if (v == std::string::npos) continue;  // padding, whitespace
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xff);
    }
  }
  return out;
}

// The decoded bytes of the DataArray `name` (without its UInt64 size header).
std::string dataArrayBytes(const std::string& vtp, const std::string& name) {
  const size_t p = vtp.find("Name=\"" + name + "\"");
  if (p == std::string::npos) return "";
  const size_t start = vtp.find('>', p) + 1;
  const std::string bytes = unbase64(vtp.substr(start, vtp.find("</DataArray>", start) - start));
  std::uint64_t size = 0;
  std::memcpy(&size, bytes.data(), sizeof size);
  REQUIRE(size + sizeof size == bytes.size());
  return bytes.substr(sizeof size);
}

}  // namespace

TEST_CASE("result.h5 snapshots read back bit for bit with the HDF5 C API", "[sim][output]") {
  const std::string dir = test::scratchDir("h5-roundtrip");
  const std::string path = dir + "/result.h5";
  const Snapshot a = oddSnapshot(1000), b = oddSnapshot(3);
  const std::string big_config(100000, 'x');  // beyond HDF5's 64 kB compact attribute limit
  {
    ResultWriter w(path, test::tinyDef(), {"run.toml", "# config\n" + big_config});
    w.writeSnapshot(a, 0);
    w.writeSnapshot(b, 1234);
    w.writeObservable("pile_height_mm", 42.5, "mm", {{"uncertainty", 0.5}});
    TimeSeries force{"force_time", "N", {0.0, 0.001}, {0.0, 1.5}};
    w.writeObservable(force);
    CHECK_FALSE(std::filesystem::exists(path));  // still under its temporary name
    w.close();
  }
  REQUIRE(std::filesystem::exists(path));
  H5File f(path);
  REQUIRE(f.id >= 0);
  std::vector<hsize_t> dims;
  const auto position =
      readDataset<double>(f.id, "/particles/snapshots/000000/position", H5T_NATIVE_DOUBLE, &dims);
  CHECK(dims == std::vector<hsize_t>{1000, 3});
  CHECK(sameBits(position, a.position.data(), a.position.size() * sizeof(Vec3)));
  const auto velocity =
      readDataset<double>(f.id, "/particles/snapshots/000000/velocity", H5T_NATIVE_DOUBLE);
  CHECK(sameBits(velocity, a.velocity.data(), a.velocity.size() * sizeof(Vec3)));
  const auto omega =
      readDataset<double>(f.id, "/particles/snapshots/000000/angular_velocity", H5T_NATIVE_DOUBLE);
  CHECK(sameBits(omega, a.omega.data(), a.omega.size() * sizeof(Vec3)));
  const auto radius =
      readDataset<double>(f.id, "/particles/snapshots/000000/radius", H5T_NATIVE_DOUBLE);
  CHECK(sameBits(radius, a.radius.data(), a.radius.size() * sizeof(double)));
  const auto id =
      readDataset<std::int64_t>(f.id, "/particles/snapshots/000000/id", H5T_NATIVE_INT64);
  CHECK(id == a.id);
  const auto material =
      readDataset<std::int32_t>(f.id, "/particles/snapshots/000000/material", H5T_NATIVE_INT32);
  CHECK(material == a.material);
  const auto id_b =
      readDataset<std::int64_t>(f.id, "/particles/snapshots/000001/id", H5T_NATIVE_INT64);
  CHECK(id_b == b.id);

  const double time = test::readDoubleAttr(f.id, "/particles/snapshots/000000", "time_s");
  CHECK(std::memcmp(&time, &a.time, sizeof time) == 0);
  CHECK(test::readStringAttr(f.id, "/particles/snapshots/000000/position", "unit") == "m");
  CHECK(test::readStringAttr(f.id, "/particles/snapshots/000000/velocity", "unit") == "m/s");
  CHECK(test::readStringAttr(f.id, "/particles/snapshots/000000/angular_velocity", "unit") ==
        "rad/s");
  CHECK(test::readStringAttr(f.id, "/particles/snapshots/000000/radius", "unit") == "m");

  CHECK(test::readStringAttr(f.id, "/metadata", "config_toml") == "# config\n" + big_config);
  CHECK(test::readStringAttr(f.id, "/metadata", "graintwin_version") == GRAINTWIN_VERSION);
  CHECK(test::readStringAttr(f.id, "/metadata", "schema") == kResultSchema);
  const auto def =
      nlohmann::json::parse(test::readStringAttr(f.id, "/metadata", "definition_json"));
  CHECK(def["simulation"]["dt_s"] == 1e-5);
  CHECK(def["material"][0]["density_kg_m3"] == 1430);
  CHECK(def["wall"][1]["axis"] == nlohmann::json::array({0.0, 0.0, 1.0}));
  const auto height = readDataset<double>(f.id, "/observables/pile_height_mm", H5T_NATIVE_DOUBLE);
  CHECK(height == std::vector<double>{42.5});
  CHECK(test::readStringAttr(f.id, "/observables/pile_height_mm", "unit") == "mm");
  CHECK(test::readDoubleAttr(f.id, "/observables/pile_height_mm", "uncertainty") == 0.5);
  CHECK(test::readStringAttr(f.id, "/observables/force_time", "kind") == "time_series");
  CHECK(readDataset<double>(f.id, "/observables/force_time/value", H5T_NATIVE_DOUBLE) ==
        std::vector<double>{0.0, 1.5});
  CHECK(test::readStringAttr(f.id, "/observables/force_time/value", "unit") == "N");
}

TEST_CASE("an interrupted write leaves no file at the target name", "[sim][output]") {
  const std::string dir = test::scratchDir("interrupted");
  const std::string path = dir + "/result.h5";
  {
    ResultWriter w(path, test::tinyDef(), {});
    w.writeSnapshot(oddSnapshot(10), 0);
    CHECK(std::filesystem::exists(w.tempPath()));
  }  // destroyed without close(): as when an exception unwinds the run
  CHECK_FALSE(std::filesystem::exists(path));
  CHECK(test::filesContaining(dir, "result.h5").empty());  // the temporary is gone too

  // A complete older file stays untouched by an abandoned rewrite.
  {
    ResultWriter w(path, test::tinyDef(), {});
    w.close();
  }
  const auto before = std::filesystem::last_write_time(path);
  {
    ResultWriter w(path, test::tinyDef(), {});
    w.writeSnapshot(oddSnapshot(10), 0);
  }
  CHECK(std::filesystem::last_write_time(path) == before);
  CHECK(test::filesContaining(dir, ".tmp.").empty());
}

TEST_CASE("particle VTK is well-formed XML holding every point", "[sim][output][vtk]") {
  const Snapshot s = oddSnapshot(37);
  const std::string vtp = particlesVtp(s);
  CHECK(xmlProblem(vtp) == "");
  CHECK(attributeOf(vtp, "NumberOfPoints") == "37");
  CHECK(attributeOf(vtp, "NumberOfVerts") == "37");
  const std::string position = dataArrayBytes(vtp, "position");
  CHECK(position.size() == 37 * 3 * sizeof(double));
  CHECK(std::memcmp(position.data(), s.position.data(), position.size()) == 0);
  const std::string radius = dataArrayBytes(vtp, "radius");
  CHECK(std::memcmp(radius.data(), s.radius.data(), radius.size()) == 0);
  CHECK(dataArrayBytes(vtp, "id").size() == 37 * sizeof(std::int64_t));
  CHECK(dataArrayBytes(vtp, "material").size() == 37 * sizeof(std::int32_t));
  CHECK(dataArrayBytes(vtp, "offsets").size() == 37 * sizeof(std::int64_t));
  CHECK(xmlProblem(particlesVtp(Snapshot{})) == "");
}

TEST_CASE("base64 follows RFC 4648", "[sim][output][vtk]") {
  CHECK(base64("", 0) == "");
  CHECK(base64("f", 1) == "Zg==");
  CHECK(base64("fo", 2) == "Zm8=");
  CHECK(base64("foo", 3) == "Zm9v");
  CHECK(base64("foobar", 6) == "Zm9vYmFy");
}

TEST_CASE("walls become meshes: planes clipped to the domain, circles as polygons",
          "[sim][output][vtk]") {
  const Vec3 lo{-1, -2, 0}, hi{1, 2, 3};
  const auto floor = clipPlaneToBox({0, 0, 0}, {0, 0, 1}, lo, hi);
  REQUIRE(floor.size() == 4);
  for (const auto& p : floor) {
    CHECK(std::abs(p.x) == Approx(1));
    CHECK(std::abs(p.y) == Approx(2));
    CHECK(p.z == Approx(0).margin(1e-12));
  }
  CHECK(clipPlaneToBox({0, 0, 5}, {0, 0, 1}, lo, hi).empty());  // misses the box
  // A diagonal plane through the centre cuts the box in a hexagon.
  CHECK(clipPlaneToBox({0, 0, 1.5}, {1 / 2.0, 1 / 4.0, 1 / 3.0}, lo, hi).size() == 6);

  PolyMesh mesh;
  const sim::SimulationDef def = test::tinyDef();
  appendWallMesh(def.walls[0], 0, def.domain_min, def.domain_max, mesh);
  appendWallMesh(def.walls[1], 1, def.domain_min, def.domain_max, mesh);
  CHECK(mesh.polys.size() == 1 + kCircleSegments);
  CHECK(mesh.points.size() == 4 + 2 * kCircleSegments);
  const std::string vtp = wallsVtp(mesh, {"floor", "tube"});
  CHECK(xmlProblem(vtp) == "");
  CHECK(attributeOf(vtp, "NumberOfPolys") == std::to_string(1 + kCircleSegments));
}

TEST_CASE("walls.csv has one column per wall component and one row per sample",
          "[sim][output][csv]") {
  std::vector<WallForceHistory> walls(2);
  walls[0].name = "floor";
  walls[1].name = "lid";
  for (int k = 0; k < 3; ++k)
    for (auto& w : walls) {
      w.time.push_back(0.001 * k);
      w.force.push_back({0.1 * k, -0.0, 1.0 / 3.0});
      w.torque.push_back({0, 0, 1e-7 * k});
    }
  const std::string csv = wallsCsv(walls);
  std::vector<std::string> lines;
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() == 4);
  CHECK(lines[0] ==
        "time_s,floor_fx_N,floor_fy_N,floor_fz_N,floor_tx_Nm,floor_ty_Nm,floor_tz_Nm,"
        "lid_fx_N,lid_fy_N,lid_fz_N,lid_tx_Nm,lid_ty_Nm,lid_tz_Nm");
  CHECK(lines[2] ==
        "0.001,0.1,-0,0.3333333333333333,0,0,1e-07,0.1,-0,0.3333333333333333,0,0,1e-07");
  CHECK(std::stod(formatDouble(0.1 + 0.2)) == 0.1 + 0.2);  // round-trips exactly

  walls[1].time.pop_back();
  CHECK_THROWS_AS(wallsCsv(walls), graintwin::Error);
}

TEST_CASE("a run's outputs: result.h5, vtk/, walls.csv and summary.json agree", "[sim][output]") {
  const std::string dir = test::scratchDir("run-outputs");
  Simulation s(test::tinyDef());
  RunOutputs outputs(dir, s, {"tiny.toml", "# tiny\n"});
  outputs.snapshot(s);
  outputs.snapshot(s);  // same step: written once
  while (s.time() + 0.5 * s.dt() < s.def().end_time) {
    s.step();
    if (outputs.snapshotDue(s)) outputs.snapshot(s);
  }
  outputs.snapshot(s);
  CHECK_FALSE(std::filesystem::exists(dir + "/summary.json"));
  CHECK_FALSE(std::filesystem::exists(dir + "/result.h5"));
  outputs.finish(s, summarize(s, 0.5, RunStop::end_time, 0));
  CHECK(outputs.snapshots() == 5);  // t = 0, 1, 2, 3, 4 ms

  const auto summary = nlohmann::json::parse(test::readFile(dir + "/summary.json"));
  CHECK(summary["particles"] == 2);
  CHECK(summary["steps"] == 400);
  CHECK(summary["snapshots"] == 5);
  CHECK(summary["completed"] == true);
  CHECK(summary["simulated_time_s"].get<double>() == Approx(0.004));
  CHECK(summary["walls"]["floor"]["force_N"].size() == 3);
  CHECK(summary["walls"]["floor"]["force_N"][2].get<double>() < 0);  // pressed down
  CHECK(summary["time_step"]["rayleigh_time_s"].get<double>() > 0);

  H5File f(dir + "/result.h5");
  REQUIRE(f.id >= 0);
  const Snapshot last = s.snapshot();
  const auto position =
      readDataset<double>(f.id, "/particles/snapshots/000004/position", H5T_NATIVE_DOUBLE);
  CHECK(sameBits(position, last.position.data(), last.position.size() * sizeof(Vec3)));
  std::vector<hsize_t> dims;
  const auto force = readDataset<double>(f.id, "/walls/floor/force", H5T_NATIVE_DOUBLE, &dims);
  const auto& history = s.wallForces()[0];
  CHECK(dims == std::vector<hsize_t>{history.force.size(), 3});
  CHECK(sameBits(force, history.force.data(), history.force.size() * sizeof(Vec3)));
  CHECK(test::readStringAttr(f.id, "/walls/floor/torque", "unit") == "N m");
  CHECK(test::readStringAttr(f.id, "/run", "stop_reason") == "end_time");

  const std::string csv = test::readFile(dir + "/walls.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == static_cast<long>(history.time.size() + 1));
  CHECK(csv.rfind("time_s,floor_fx_N,", 0) == 0);
  CHECK(csv.find(",tube_tz_Nm\n") != std::string::npos);

  CHECK(test::filesContaining(dir + "/vtk", "particles_").size() == 5);
  CHECK(test::filesContaining(dir + "/vtk", "walls_").size() == 5);
  const std::string pvd = test::readFile(dir + "/vtk/particles.pvd");
  CHECK(xmlProblem(pvd) == "");
  CHECK(pvd.find("timestep=\"0.001\"") != std::string::npos);
  CHECK(pvd.find("file=\"particles_000000400.vtp\"") != std::string::npos);
  CHECK(test::filesContaining(dir, ".tmp.").empty());
  CHECK(test::filesContaining(dir + "/vtk", ".tmp.").empty());
}

TEST_CASE("an abandoned run leaves no result.h5 and a summary saying why", "[sim][output]") {
  const std::string dir = test::scratchDir("abandoned");
  Simulation s(test::tinyDef());
  {
    RunOutputs outputs(dir, s, {});
    outputs.snapshot(s);
    RunSummary summary = summarize(s, 0, RunStop::error, 0);
    summary.message = "particle 3 left the domain";
    outputs.abandon(summary);
  }
  CHECK_FALSE(std::filesystem::exists(dir + "/result.h5"));
  CHECK(test::filesContaining(dir, ".tmp.").empty());
  const auto summary = nlohmann::json::parse(test::readFile(dir + "/summary.json"));
  CHECK(summary["completed"] == false);
  CHECK(summary["stop_reason"] == "error");
  CHECK(summary["message"] == "particle 3 left the domain");
}

TEST_CASE("the definition JSON has every field with its unit in the key", "[sim][output]") {
  const auto j = toJson(test::tinyDef());
  for (const char* key :
       {"dt_s", "end_time_s", "gravity_m_s2", "domain_min_m", "domain_max_m", "skin_m", "threads",
        "seed", "rolling_model", "snapshot_interval_s", "wall_record_interval_s",
        "wall_force_sampling", "max_speed_m_s", "expected_impact_speed_m_s", "allow_unsafe_dt",
        "rest_kinetic_energy_j", "rest_min_time_s"})
    CHECK(j["simulation"].contains(key));
  CHECK(j["simulation"].size() == 18);  // the keys above and cohesion_model
  CHECK(j["sphere"][0]["position_m"] == nlohmann::json::array({0.0, 0.0, 0.0026}));
  CHECK(j["sphere"][1]["angular_velocity_rad_s"][1] == 3.0);
  CHECK(j["interaction"][1]["materials"] == nlohmann::json::array({"coal", "steel"}));
  CHECK(j["interaction"][1]["contact_angle_deg"] == 0.0);
  CHECK(j["interaction"][1].contains("moisture_content_wb"));
  CHECK(j["simulation"]["cohesion_model"] == "none");
  CHECK(j["shape"].is_array());
  CHECK(j["wall"][0]["normal"] == nlohmann::json::array({0.0, 0.0, 1.0}));
  CHECK(j["wall"][1]["type"] == "cylinder");
  CHECK(j["wall"][1]["length_m"] == 0.05);
}

TEST_CASE("the h5py example of docs/outputs.md reads a fresh result.h5", "[sim][output][python]") {
  std::string python;
  for (const char* candidate : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(candidate) + " -c 'import h5py' > /dev/null 2>&1").c_str()) == 0) {
      python = candidate;
      break;
    }
  if (python.empty()) {
    WARN("skipped: no python3 with h5py (python3-h5py)");
    return;
  }
  const std::string dir = test::scratchDir("h5py-example");
  Simulation s(test::tinyDef());
  RunOutputs outputs(dir, s, {"tiny.toml", "# tiny\n"}, {false});
  outputs.snapshot(s);
  for (int k = 0; k < 100; ++k) s.step();
  outputs.snapshot(s);
  outputs.finish(s, summarize(s, 0.1, RunStop::end_time, 0));

  const std::string doc = test::readFile(std::string(GRAINTWIN_SOURCE_DIR) + "/docs/outputs.md");
  const size_t start = doc.find("```python\n");
  REQUIRE(start != std::string::npos);
  std::string script = doc.substr(start + 10, doc.find("```", start + 10) - start - 10);
  const std::string doc_path = "out/example-settle/result.h5";
  REQUIRE(script.find(doc_path) != std::string::npos);
  script.replace(script.find(doc_path), doc_path.size(), dir + "/result.h5");
  test::writeFile(dir + "/example.py", script);
  const std::string log = dir + "/python.txt";
  const int rc = std::system((python + " '" + dir + "/example.py' > '" + log + "' 2>&1").c_str());
  const std::string printed = test::readFile(log);
  INFO(printed);
  CHECK(rc == 0);
  CHECK_THAT(printed, Catch::Contains("2 spheres") && Catch::Contains("end_time 100"));
}

TEST_CASE("mesh walls appear in result.h5, walls.csv, the wall VTK and the definition",
          "[sim][output]") {
  const std::string dir = test::scratchDir("mesh-walls");
  SimulationDef def = test::tinyDef();
  MeshWallDef plate;
  plate.name = "plate";
  plate.material = "steel";
  plate.source = "generated";
  plate.mesh = std::make_shared<const TriangleMesh>(
      makeRectangleMesh({0.04, 0, 0.02}, {0, 0.01, 0}, {0, 0, 0.01}, {-1, 0, 0}, 1, 1));
  def.meshes.push_back(plate);
  Simulation s(def);
  RunOutputs outputs(dir, s, {});
  outputs.snapshot(s);
  for (int k = 0; k < 100; ++k) s.step();
  outputs.snapshot(s);
  outputs.finish(s, summarize(s, 0.1, RunStop::end_time, 0));

  H5File f(dir + "/result.h5");
  REQUIRE(f.id >= 0);
  CHECK(test::readStringAttr(f.id, "/walls/plate", "type") == "mesh");
  CHECK(test::readStringAttr(f.id, "/walls/floor", "type") == "plane");
  std::vector<hsize_t> dims;
  readDataset<double>(f.id, "/walls/plate/force", H5T_NATIVE_DOUBLE, &dims);
  CHECK(dims == std::vector<hsize_t>{s.wallForces()[2].force.size(), 3});
  const auto def_json =
      nlohmann::json::parse(test::readStringAttr(f.id, "/metadata", "definition_json"));
  CHECK(def_json["mesh"][0]["triangles"] == 2);
  CHECK(def_json["mesh"][0]["file"] == "generated");
  CHECK(test::readFile(dir + "/walls.csv").find(",plate_tz_Nm\n") != std::string::npos);
  const std::string vtp = test::readFile(dir + "/vtk/walls_000000100.vtp");
  CHECK(xmlProblem(vtp) == "");
  CHECK(attributeOf(vtp, "NumberOfPolys") == std::to_string(1 + kCircleSegments + 2));
  const auto summary = nlohmann::json::parse(test::readFile(dir + "/summary.json"));
  CHECK(summary["walls"].contains("plate"));
}

TEST_CASE("summary.json tells per pour how many were asked for and placed, and why short",
          "[sim][output][pour]") {
  SimulationDef d = test::tinyDef();
  PourDef crowded;  // 300 at the first event into a box that holds a few dozen
  crowded.material = "coal";
  crowded.count = 300;
  crowded.size.radius = 0.0025;
  crowded.region_min = {-0.01, -0.01, 0.06};
  crowded.region_max = {0.01, 0.01, 0.065};
  crowded.rate = 60000;
  crowded.interval = 0.005;
  PourDef fits = crowded;  // 3 at once, with room to spare
  fits.count = 3;
  fits.rate = 0;
  fits.region_min = {-0.005, -0.005, 0.075};
  fits.region_max = {0.005, 0.005, 0.095};
  PourDef late = fits;  // starts after the end time
  late.start = 0.01;
  d.pours = {crowded, fits, late};
  Simulation s(d);
  s.run(d.end_time);
  const size_t placed = s.particles().size() - 2 - 3;
  REQUIRE(placed > 0);
  REQUIRE(placed < 300);

  const RunSummary summary = summarize(s, 0, RunStop::end_time, 0);
  const auto j = toJson(summary);
  REQUIRE(j["pours"].size() == 3);
  const auto& p0 = j["pours"][0];
  CHECK(p0["index"] == 0);
  CHECK(p0["material"] == "coal");
  CHECK(p0["requested"] == 300);
  CHECK(p0["placed"] == placed);
  CHECK(p0["complete"] == false);
  CHECK(p0["shortfall"] == "no_room");
  CHECK(j["pours"][1]["placed"] == 3);
  CHECK(j["pours"][1]["complete"] == true);
  CHECK(j["pours"][1]["shortfall"].is_null());
  CHECK(j["pours"][2]["placed"] == 0);
  CHECK(j["pours"][2]["complete"] == false);
  CHECK(j["pours"][2]["shortfall"] == "unfinished");

  const std::vector<std::string> lines = pourShortfalls(summary);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "pour[0]: placed " + std::to_string(placed) +
                        " of 300 particles: no room in the insertion region after 60 attempts "
                        "per particle (enlarge the region, lower rate_per_s or raise attempts)");
  CHECK_THAT(lines[1], Catch::StartsWith("pour[2]: placed 0 of 3 particles: the run ended"));

  // A pour that fits at once all in an event, and one at a rate that delivers all: complete.
  SimulationDef ok = test::tinyDef();
  PourDef steady = crowded;
  steady.count = 10;
  steady.rate = 2000;  // 10 per event
  ok.pours = {steady};
  Simulation t(ok);
  t.run(ok.end_time);
  CHECK(t.particles().size() == 12);
  CHECK(pourShortfalls(summarize(t, 0, RunStop::end_time, 0)).empty());
  CHECK(toJson(summarize(t, 0, RunStop::end_time, 0))["pours"][0]["complete"] == true);
}

TEST_CASE("an all-at-once pour that does not fit leaves its figures for the abandoned summary",
          "[sim][output][pour]") {
  SimulationDef d = test::tinyDef();
  PourDef pour;
  pour.material = "coal";
  pour.count = 300;
  pour.size.radius = 0.0025;
  pour.region_min = {-0.01, -0.01, 0.06};
  pour.region_max = {0.01, 0.01, 0.065};
  d.pours = {pour};
  Simulation s(d);
  CHECK_THROWS_AS(s.step(), InputError);
  const auto j = toJson(summarize(s, 0, RunStop::error, 0));
  CHECK(j["pours"][0]["placed"] == s.particles().size() - 2);
  CHECK(j["pours"][0]["shortfall"] == "no_room");
}
