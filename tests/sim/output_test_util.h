// Helpers for the output tests: a tiny scene, scratch directories, HDF5 reading.
#pragma once

#include <hdf5.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "graintwin/sim/simulation_def.h"

namespace graintwin::test {

// A fresh, empty directory under the test's working directory.
inline std::string scratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::current_path() / "output-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// 1-based line of the first occurrence of `needle` in `text` (a test failure when absent).
inline int lineContaining(const std::string& text, const std::string& needle) {
  const size_t p = text.find(needle);
  REQUIRE(p != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + p, '\n'));
}

// `text` with the first occurrence of `from` replaced by `to` (a test failure when absent).
inline std::string replacedOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t p = text.find(from);
  REQUIRE(p != std::string::npos);
  return text.replace(p, from.size(), to);
}

// Files in `dir` whose name contains `part`.
inline std::vector<std::string> filesContaining(const std::string& dir, const std::string& part) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(part) != std::string::npos)
      out.push_back(e.path().filename().string());
  return out;
}

// Two spheres dropped onto a floor, one resting on a disk: a few hundred steps of real contact.
inline sim::SimulationDef tinyDef() {
  sim::SimulationDef d;
  d.dt = 1e-5;
  d.end_time = 0.004;
  d.domain_min = {-0.05, -0.05, -0.01};
  d.domain_max = {0.05, 0.05, 0.1};
  d.threads = 1;
  d.snapshot_interval = 0.001;
  d.wall_record_interval = 5e-4;
  d.materials = {{"coal", 1e7, 0.35, 1430}, {"steel", 2e11, 0.3, 7800}};
  d.interactions = {{"coal", "coal", 0.6, 0.1, 0.55, 0.3}, {"coal", "steel", 0.45, 0.05, 0.5, 0.3}};
  d.spheres.push_back({"coal", {0, 0, 0.0026}, 0.0025, {0.1, 0, -0.2}, {}, false});
  d.spheres.push_back({"coal", {0.006, 0, 0.0025}, 0.0025, {}, {0, 3, 0}, false});
  sim::WallDef floor;
  floor.name = "floor";
  floor.material = "steel";
  floor.point = {0, 0, 0};
  floor.normal = {0, 0, 1};
  sim::WallDef tube;
  tube.name = "tube";
  tube.material = "steel";
  tube.type = sim::WallType::cylinder;
  tube.point = {0, 0, 0};
  tube.normal = {0, 0, 1};
  tube.radius = 0.03;
  tube.length = 0.05;
  d.walls = {floor, tube};
  return d;
}

// The TOML text of a tiny valid config (for CLI and config tests).
inline std::string tinyConfigToml(double end_time_s = 0.003) {
  std::ostringstream t;
  t << "[simulation]\n"
       "dt_s = 1e-5\n"
       "end_time_s = "
    << end_time_s
    << "\n"
       "domain_min_m = [-0.05, -0.05, -0.01]\n"
       "domain_max_m = [0.05, 0.05, 0.1]\n"
       "threads = 1\n"
       "snapshot_interval_s = 0.001\n"
       "\n"
       "[[material]]\n"
       "name = \"coal\"\n"
       "youngs_modulus_pa = 1e7\n"
       "density_kg_m3 = 1430\n"
       "\n"
       "[[material]]\n"
       "name = \"steel\"\n"
       "youngs_modulus_pa = 2e11\n"
       "poisson_ratio = 0.3\n"
       "density_kg_m3 = 7800\n"
       "\n"
       "[[interaction]]\n"
       "materials = [\"coal\", \"coal\"]\n"
       "static_friction = 0.6\n"
       "restitution = 0.55\n"
       "\n"
       "[[interaction]]\n"
       "materials = [\"coal\", \"steel\"]\n"
       "static_friction = 0.45\n"
       "restitution = 0.5\n"
       "\n"
       "[[fill]]\n"
       "material = \"coal\"\n"
       "count = 27\n"
       "region_min_m = [-0.01, -0.01, 0.001]\n"
       "region_max_m = [0.01, 0.01, 0.02]\n"
       "[fill.size]\n"
       "radius_m = 0.0025\n"
       "\n"
       "[[wall]]\n"
       "name = \"floor\"\n"
       "type = \"plane\"\n"
       "material = \"steel\"\n"
       "point_m = [0, 0, 0]\n"
       "normal = [0, 0, 1]\n";
  return t.str();
}

// The tiny scene in a cylindrical tube (radius 30 mm), until `end_time_s`, with a snapshot
// every 50 ms: seconds of stepping for an end time of a few s (the CLI resume and lock tests).
inline std::string tinyTubeConfigToml(double end_time_s) {
  std::string text = tinyConfigToml(end_time_s);
  const std::string interval = "snapshot_interval_s = 0.001\n";
  text.replace(text.find(interval), interval.size(), "snapshot_interval_s = 0.05\n");
  return text +
         "\n[[wall]]\nname = \"tube\"\ntype = \"cylinder\"\nmaterial = \"steel\"\n"
         "point_m = [0, 0, 0]\naxis = [0, 0, 1]\nradius_m = 0.03\nlength_m = 0.05\n";
}

// Reading result.h5 back with the C API.
struct H5File {
  explicit H5File(const std::string& path)
      : id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
  hid_t id;
};

// A dataset's raw values in `memory_type` and its dimensions.
template <class T>
std::vector<T> readDataset(hid_t file, const std::string& path, hid_t memory_type,
                           std::vector<hsize_t>* dims = nullptr) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> d(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  hsize_t count = 1;
  for (hsize_t x : d) count *= x;
  std::vector<T> values(count);
  if (count > 0) H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  if (dims) *dims = d;
  H5Sclose(space);
  H5Dclose(set);
  return values;
}

// A string attribute of the object at `path` ("" when absent).
inline std::string readStringAttr(hid_t file, const std::string& path, const std::string& name) {
  const hid_t object = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  if (object < 0) return "";
  std::string value;
  if (H5Aexists(object, name.c_str()) > 0) {
    const hid_t attr = H5Aopen(object, name.c_str(), H5P_DEFAULT);
    const hid_t type = H5Aget_type(attr);
    if (H5Tis_variable_str(type) > 0) {
      char* text = nullptr;
      H5Aread(attr, type, &text);
      value = text ? text : "";
      H5free_memory(text);
    } else {
      value.resize(H5Tget_size(type));
      H5Aread(attr, type, value.data());
      while (!value.empty() && value.back() == '\0') value.pop_back();
    }
    H5Tclose(type);
    H5Aclose(attr);
  }
  H5Oclose(object);
  return value;
}

inline double readDoubleAttr(hid_t file, const std::string& path, const std::string& name) {
  const hid_t object = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  double value = -1;
  const hid_t attr = H5Aopen(object, name.c_str(), H5P_DEFAULT);
  H5Aread(attr, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attr);
  H5Oclose(object);
  return value;
}

}  // namespace graintwin::test
