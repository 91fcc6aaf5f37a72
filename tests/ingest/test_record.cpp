// Ingest to an HDF5 record and back: raw values bit-identical, repairs listed, frames stored,
// schema versions checked, outputs atomic, the layout readable from Python.
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>

#include "../input_error_of.h"
#include "graintwin/core/error.h"
#include "graintwin/core/sha256.h"
#include "graintwin/ingest/experiment.h"
#include "graintwin/ingest/record.h"

using namespace graintwin;
using namespace graintwin::ingest;
using graintwin::testing::inputErrorOf;
namespace fs = std::filesystem;

namespace {

constexpr double g = 9.80665;

// A fresh, empty folder for one test.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("graintwin-ingest-test-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kManifest = R"(schema_version = 1
[experiment]
id = "roundtrip"
date = "2026-03-01T09:30:00Z"
operator = "test"
[rig]
type = "hopper"
[rig.hopper]
inner_width_mm = 120
opening_diameter_mm = 40
[rig.platform]
drop_height_mm = 200
[material]
name = "washed coal"
moisture_wb_percent = 7.5
[camera]
fps = 250
resolution_px = [32, 24]
mm_per_px = 0.5
[load_cell]
sampling_rate_hz = 1000
reading_unit = "mV"
calibration_factor = 20.0
calibration_unit = "N/mV"
calibration_offset = 0.125
[files]
load_cell_csv = "cell.csv"
frames = "frames/f_%03d.png"
[events]
gate_open_time_s = 0.5
)";

struct Generated {
  std::vector<double> time_ms, reading_mV;
  std::vector<cv::Mat> frames;
};

// A hopper signal in mV (20 N/mV, offset 0.125 mV) written with 17 significant digits.
Generated makeExperiment(const fs::path& dir) {
  Generated out;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.002);
  const double flow = 0.3, mass = 1.2, tf = std::sqrt(2 * 0.2 / g);
  std::string csv = "# roundtrip\ntime (ms),bridge (mV)\n";
  char line[96];
  for (int i = 0; i < 6000; ++i) {
    const double t = i * 1e-3, s = t - 0.5;
    double f = 0;
    if (s >= tf) f = s < mass / flow + tf ? flow * g * s : mass * g;
    out.time_ms.push_back(i);
    out.reading_mV.push_back(0.125 + f / 20.0 + noise(rng));
    std::snprintf(line, sizeof line, "%d,%.17g\n", i, out.reading_mV.back());
    csv += line;
  }
  writeText(dir / "cell.csv", csv);
  writeText(dir / "manifest.toml", kManifest);
  fs::create_directories(dir / "frames");
  for (int k = 0; k < 3; ++k) {
    cv::Mat image(24, 32, CV_8UC3);
    cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::imwrite((dir / "frames" / ("f_00" + std::to_string(k) + ".png")).string(), image);
    out.frames.push_back(image);
  }
  return out;
}

bool noTemporaryFiles(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp.") != std::string::npos) return false;
  return true;
}

}  // namespace

TEST_CASE("round trip: raw values and files bit-identical, observables in place", "[record]") {
  const fs::path dir = freshDir("roundtrip");
  const Generated input = makeExperiment(dir);
  const std::string output = (dir / "record.h5").string();
  ingestExperiment(dir.string(), output);
  CHECK(noTemporaryFiles(dir));

  const ExperimentRecord r = readRecord(output);
  CHECK(r.schema_version == kRecordSchemaVersion);
  CHECK(r.manifest.text == kManifest);
  CHECK(r.manifest.id == "roundtrip");
  REQUIRE(r.load_cell.present);
  CHECK(r.load_cell.reading_raw == input.reading_mV);  // exact doubles
  CHECK(r.load_cell.time_raw == input.time_ms);
  CHECK(r.load_cell.reading_unit == "mV");
  CHECK(r.load_cell.time_unit == "ms");
  CHECK(readEmbeddedLoadCellFile(output) == readText(dir / "cell.csv"));

  // Converted: 20 N/mV * (reading - 0.125 mV).
  REQUIRE(r.load_cell.force.size() == input.reading_mV.size());
  CHECK(r.load_cell.force.value[100] == Approx(20.0 * (input.reading_mV[100] - 0.125)));
  CHECK(r.load_cell.force.time[100] == Approx(0.1));

  // Provenance: SHA-256 of the inputs as computed independently here.
  bool csv_listed = false;
  for (const auto& i : r.inputs)
    if (i.role == "load_cell_csv") {
      csv_listed = true;
      CHECK(i.sha256 == sha256Hex(readText(dir / "cell.csv")));
      CHECK(i.size == fs::file_size(dir / "cell.csv"));
      CHECK(i.embedded);
    }
  CHECK(csv_listed);

  // Frames: hashes and pixels.
  REQUIRE(r.frames.present);
  REQUIRE(r.frames.files.size() == 3);
  CHECK(r.frames.sha256[1] == sha256Hex(readText(dir / r.frames.files[1])));
  CHECK(r.frames.pixel_shape == std::vector<std::uint64_t>{3, 24, 32, 3});
  const auto pixels = readEmbeddedFrame(output, 2);
  REQUIRE(pixels.size() == 24 * 32 * 3);
  CHECK(std::equal(pixels.begin(), pixels.end(), input.frames[2].data));

  // Observables.
  const auto* arrival = r.observable("arrival_time_s");
  REQUIRE(arrival);
  CHECK(arrival->unit == "s");
  CHECK(std::abs(arrival->value - std::sqrt(2 * 0.2 / g)) < 2e-3);
  CHECK(arrival->attributes.at("uncertainty") > 0);
  const auto* flow = r.observable("mass_flow_rate_kg_s");
  REQUIRE(flow);
  CHECK(flow->value == Approx(0.3).epsilon(0.01));
  CHECK(flow->attributes.count("fit_window_start_s"));
  REQUIRE(r.observable("discharged_mass_kg"));
  CHECK(r.observable("discharged_mass_kg")->value == Approx(1.2).epsilon(0.005));
  const auto* force_time = r.seriesObservable("force_time");
  REQUIRE(force_time);
  CHECK(force_time->series.unit == "N");
  CHECK(force_time->series.time.front() == Approx(-0.5));
  CHECK(r.events.at("gate_open_time_s") == 0.5);
  const std::string summary = describeRecord(r);
  CHECK_THAT(summary, Catch::Contains("mass_flow_rate_kg_s") && Catch::Contains("hopper") &&
                          Catch::Contains("sha256"));
  fs::remove_all(dir);
}

TEST_CASE("the synthetic hopper example gives the physics it was made with", "[record][examples]") {
  const fs::path dir = freshDir("example");
  const std::string output = (dir / "hopper.h5").string();
  const auto r =
      ingestExperiment(GRAINTWIN_SOURCE_DIR "/datasets/examples/hopper-synthetic", output);
  const double tf = std::sqrt(2 * 0.2 / g);
  REQUIRE(r.observable("arrival_time_s"));
  CHECK(std::abs(r.observable("arrival_time_s")->value - tf) < 2e-3);
  CHECK(r.observable("mass_flow_rate_kg_s")->value == Approx(0.25).epsilon(0.01));
  CHECK(r.observable("discharged_mass_kg")->value == Approx(2.0).epsilon(0.005));
  CHECK(r.observable("discharge_time_s")->value == Approx(7.2).epsilon(0.01));
  CHECK(r.events.at("tare_offset_N") == Approx(3.2).margin(0.01));
  CHECK(r.warnings.empty());
  fs::remove_all(dir);
}

TEST_CASE("the slump example ingests its rendered frame", "[record][examples]") {
  const fs::path dir = freshDir("slump");
  const std::string example = GRAINTWIN_SOURCE_DIR "/datasets/examples/slump-synthetic";
  const std::string output = (dir / "slump.h5").string();
  const auto r = ingestExperiment(example, output);
  REQUIRE(r.frames.present);
  REQUIRE(r.frames.files == std::vector<std::string>{"frames/frame_0000.png"});
  CHECK(r.frames.sha256[0] == sha256Hex(readText(fs::path(example) / "frames/frame_0000.png")));
  CHECK(r.warnings.empty());
  const auto back = readRecord(output);
  CHECK(back.manifest.rig.type == RigType::slump);
  CHECK(back.frames.pixel_shape == std::vector<std::uint64_t>{1, 480, 640, 3});
  const cv::Mat image = cv::imread(example + "/frames/frame_0000.png", cv::IMREAD_UNCHANGED);
  REQUIRE(image.isContinuous());
  const auto pixels = readEmbeddedFrame(output, 0);
  REQUIRE(pixels.size() == image.total() * image.elemSize());
  CHECK(std::equal(pixels.begin(), pixels.end(), image.data));
  fs::remove_all(dir);
}

TEST_CASE("allowed repairs are listed in the record", "[record][repair]") {
  const fs::path dir = freshDir("repairs");
  makeExperiment(dir);
  std::string csv = readText(dir / "cell.csv");
  csv.insert(csv.find("\n10,") + 1, "9,0.125\n");  // duplicates the time of line 12
  writeText(dir / "cell.csv", csv);
  const std::string output = (dir / "r.h5").string();
  auto e = [&] {
    try {
      ingestExperiment(dir.string(), output);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  }();
  CHECK_THAT(e, Catch::Contains("cell.csv:13:1") && Catch::Contains("duplicated time"));
  CHECK_FALSE(fs::exists(output));
  CHECK(noTemporaryFiles(dir));

  std::string manifest = kManifest;
  manifest += "[load_cell.repair]\nduplicate_time = \"drop\"\n";
  manifest.replace(manifest.find("[events]"), 0, "");
  // [load_cell.repair] after [events] is still valid TOML (a sub-table of load_cell).
  writeText(dir / "manifest.toml", manifest);
  ingestExperiment(dir.string(), output);
  const auto r = readRecord(output);
  REQUIRE(r.load_cell.repairs.size() == 1);
  CHECK_THAT(r.load_cell.repairs[0], Catch::StartsWith("line 13: duplicate_time_dropped"));
  CHECK(r.load_cell.reading_raw.size() == 6001);  // raw keeps the repaired row
  CHECK(r.load_cell.force.size() == 6000);
  fs::remove_all(dir);
}

TEST_CASE("records of another schema or version are refused", "[record][errors]") {
  const fs::path dir = freshDir("schema");
  const std::string path = (dir / "x.h5").string();
  auto makeFile = [&](const char* schema, long long version) {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    const hid_t a = H5Acreate2(file, "schema", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, &schema);
    const hid_t b =
        H5Acreate2(file, "schema_version", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(b, H5T_NATIVE_LLONG, &version);
    H5Aclose(a);
    H5Aclose(b);
    H5Tclose(type);
    H5Sclose(space);
    H5Fclose(file);
  };
  auto message = [&] {
    try {
      readRecord(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  makeFile(kRecordSchema, 99);
  CHECK_THAT(message(), Catch::Contains("record schema version 99 is not supported; this graintwin "
                                        "reads version 1"));
  makeFile(kRecordSchema, 1);  // the right header, nothing else
  CHECK_THAT(message(), Catch::StartsWith(path + ": '/'") &&
                            Catch::Contains("lacks the attribute 'graintwin_version'"));
  makeFile("someone.else", 1);
  CHECK_THAT(message(), Catch::Contains("not a graintwin experiment record"));
  writeText(path, "not hdf5 at all");
  CHECK_THAT(message(), Catch::Contains("not an HDF5 file"));
  fs::remove_all(dir);
}

TEST_CASE("bad experiment folders name what is missing", "[record][errors]") {
  const fs::path dir = freshDir("missing");
  CHECK_THROWS_WITH(buildRecord((dir / "nope").string()), Catch::Contains("not a directory"));
  CHECK_THROWS_WITH(buildRecord(dir.string()), Catch::Contains("has no manifest"));
  makeExperiment(dir);
  fs::remove(dir / "cell.csv");
  CHECK_THROWS_WITH(buildRecord(dir.string()),
                    Catch::Contains("files.load_cell_csv") && Catch::Contains("no such file"));
  makeExperiment(dir);
  fs::remove(dir / "frames" / "f_000.png");
  fs::remove(dir / "frames" / "f_001.png");
  fs::remove(dir / "frames" / "f_002.png");
  CHECK_THROWS_WITH(buildRecord(dir.string()), Catch::Contains("no frame found"));
  fs::remove_all(dir);
}

TEST_CASE("the record reads in Python with h5py as documented", "[record][python]") {
  std::string python;
  for (const char* candidate : {"/usr/bin/python3", "python3"})
    if (std::system((std::string(candidate) + " -c \"import h5py\" > /dev/null 2>&1").c_str()) ==
        0) {
      python = candidate;
      break;
    }
  if (python.empty()) {
    WARN("skipped: python3 with h5py not found (scripts/setup.sh installs python3-h5py)");
    return;
  }
  const fs::path dir = freshDir("python");
  makeExperiment(dir);
  const std::string output = (dir / "record.h5").string();
  const auto r = ingestExperiment(dir.string(), output);
  // The documented example of docs/record-schema.md, printing what C++ checks.
  const std::string script = R"(
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["schema"] == "graintwin.experiment-record", f.attrs["schema"]
    assert int(f.attrs["schema_version"]) == 1
    obs = f["observables"]
    a = obs["arrival_time_s"]
    print("arrival", repr(float(a[()])), a.attrs["unit"], repr(float(a.attrs["uncertainty"])))
    ft = obs["force_time"]
    print("force_time", ft["time"].shape[0], ft["value"].attrs["unit"], repr(float(ft["value"][1000])))
    raw = f["raw/load_cell"]
    print("raw", raw["reading"].attrs["unit"], repr(float(raw["reading"][123])))
    print("rig", f["rig"].attrs["type"], repr(float(f["rig/platform/drop_height_mm"][()])))
    print("frames", f["frames/pixels"].shape)
    manifest = f["manifest"][()].decode()
    print("manifest_lines", len(manifest.splitlines()))
)";
  writeText(dir / "read.py", script);
  const std::string out_file = (dir / "py.txt").string();
  const int rc = std::system(
      (python + " " + (dir / "read.py").string() + " " + output + " > " + out_file + " 2>&1")
          .c_str());
  const std::string printed = readText(out_file);
  INFO(printed);
  REQUIRE(rc == 0);
  auto expect = [](double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", v);
    return std::stod(text);
  };
  std::istringstream in(printed);
  std::string word, unit;
  double value = 0, uncertainty = 0;
  in >> word >> value >> unit >> uncertainty;
  CHECK(word == "arrival");
  CHECK(value == expect(r.observable("arrival_time_s")->value));
  CHECK(unit == "s");
  CHECK(uncertainty == expect(r.observable("arrival_time_s")->attributes.at("uncertainty")));
  size_t samples = 0;
  in >> word >> samples >> unit >> value;
  CHECK(samples == r.seriesObservable("force_time")->series.size());
  CHECK(unit == "N");
  CHECK(value == r.seriesObservable("force_time")->series.value[1000]);
  in >> word >> unit >> value;
  CHECK(unit == "mV");
  CHECK(value == r.load_cell.reading_raw[123]);
  const std::string_view manifest_text = kManifest;
  const auto manifest_lines = std::count(manifest_text.begin(), manifest_text.end(), '\n');
  CHECK_THAT(printed, Catch::Contains("rig hopper 200.0") && Catch::Contains("(3, 24, 32, 3)") &&
                          Catch::Contains("manifest_lines " + std::to_string(manifest_lines)));
  fs::remove_all(dir);
}

namespace {

// Mass in g at 1 kHz from 09:00:00 UTC for 6 s; 0.3 kg/s from the arrival, 1.2 kg in all. The
// gate opening is the ISO-8601 `gate_timestamp`. Returns the readings as written.
std::vector<double> makeIsoExperiment(const fs::path& dir, const std::string& gate_timestamp) {
  std::string manifest = kManifest;
  manifest.replace(manifest.find("reading_unit = \"mV\""),
                   std::string("reading_unit = \"mV\"").size(), "");
  for (const char* key :
       {"calibration_factor = 20.0\n", "calibration_unit = \"N/mV\"\n",
        "calibration_offset = 0.125\n", "[camera]\n", "fps = 250\n", "resolution_px = [32, 24]\n",
        "mm_per_px = 0.5\n", "frames = \"frames/f_%03d.png\"\n"})
    manifest.replace(manifest.find(key), std::string(key).size(), "");
  manifest.replace(manifest.find("gate_open_time_s = 0.5"),
                   std::string("gate_open_time_s = 0.5").size(),
                   "gate_open_timestamp = \"" + gate_timestamp + "\"");
  writeText(dir / "manifest.toml", manifest);
  const double flow = 0.3, mass = 1.2, tf = std::sqrt(2 * 0.2 / g);
  std::string csv = "Timestamp;Masse [g]\n";
  std::vector<double> grams;
  char line[96];
  for (int i = 0; i < 6000; ++i) {
    const double s = i * 1e-3 - 0.5;
    double m = 0;
    if (s >= tf) m = s < mass / flow + tf ? flow * s : mass;
    grams.push_back(std::round(m * 1e6) / 1e3);  // 3 decimals of a gram
    std::snprintf(line, sizeof line, "2026-03-01T09:00:%02d.%03dZ;%.3f\n", i / 1000, i % 1000,
                  grams.back());
    csv += line;
  }
  writeText(dir / "cell.csv", csv);
  return grams;
}

}  // namespace

TEST_CASE("ISO-8601 timestamps and a mass reading in g ingest end to end", "[record]") {
  const fs::path dir = freshDir("iso");
  const std::vector<double> grams = makeIsoExperiment(dir, "2026-03-01T10:00:00.500+01:00");
  const double flow = 0.3, tf = std::sqrt(2 * 0.2 / g);
  const std::string output = (dir / "iso.h5").string();
  ingestExperiment(dir.string(), output);
  const auto r = readRecord(output);
  REQUIRE(r.load_cell.timestamp_ns.size() == 6000);
  CHECK(r.load_cell.time_unit == "iso8601");
  CHECK(r.load_cell.timestamp_ns[1234] - r.load_cell.timestamp_ns[0] == 1234000000LL);
  CHECK(r.load_cell.reading_raw == grams);
  CHECK(r.load_cell.reading_unit == "g");
  // g -> N with the standard gravity of the manifest's default.
  CHECK(r.load_cell.force.value[5000] == Approx(grams[5000] * 1e-3 * g));
  CHECK(r.events.at("gate_open_time_s") == Approx(0.5).margin(1e-9));
  REQUIRE(r.observable("arrival_time_s"));
  CHECK(std::abs(r.observable("arrival_time_s")->value - tf) < 2e-3);
  CHECK(r.observable("mass_flow_rate_kg_s")->value == Approx(flow).epsilon(0.01));
  fs::remove_all(dir);
}

TEST_CASE("a frame that does not decode fails the ingest and leaves no output",
          "[record][errors]") {
  const fs::path dir = freshDir("badframe");
  makeExperiment(dir);
  writeText(dir / "frames" / "f_001.png", "not a png");
  const std::string output = (dir / "record.h5").string();
  CHECK_THROWS_WITH(ingestExperiment(dir.string(), output),
                    Catch::Contains("f_001.png") && Catch::Contains("cannot decode the image"));
  CHECK_FALSE(fs::exists(output));
  CHECK(noTemporaryFiles(dir));
  CHECK_THROWS_WITH(ingestExperiment(dir.string(), (dir / "no" / "such" / "r.h5").string()),
                    Catch::Contains("does not exist"));
  fs::remove_all(dir);
}

TEST_CASE("inspect describes records and the observables of other graintwin files", "[record]") {
  const fs::path dir = freshDir("inspect");
  makeExperiment(dir);
  const std::string record = (dir / "record.h5").string();
  ingestExperiment(dir.string(), record);
  CHECK_THAT(inspectFile(record),
             Catch::StartsWith("graintwin experiment record") && Catch::Contains("arrival_time_s"));

  // A simulation result in the shared layout: schema on /metadata, one scalar observable.
  const std::string result = (dir / "result.h5").string();
  {
    const hid_t file = H5Fcreate(result.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t metadata = H5Gcreate2(file, "metadata", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const hid_t text = H5Tcopy(H5T_C_S1);
    H5Tset_size(text, H5T_VARIABLE);
    const char* schema = "graintwin.simulation-result";
    const long long version = 1;
    hid_t a = H5Acreate2(metadata, "schema", text, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, text, &schema);
    H5Aclose(a);
    a = H5Acreate2(metadata, "schema_version", H5T_STD_I64LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, &version);
    H5Aclose(a);
    const hid_t observables =
        H5Gcreate2(file, "observables", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double angle = 33.25;
    const hid_t set = H5Dcreate2(observables, "angle_of_repose_deg", H5T_IEEE_F64LE, scalar,
                                 H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &angle);
    const char* unit = "deg";
    a = H5Acreate2(set, "unit", text, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, text, &unit);
    H5Aclose(a);
    H5Dclose(set);
    H5Gclose(observables);
    H5Tclose(text);
    H5Sclose(scalar);
    H5Gclose(metadata);
    H5Fclose(file);
  }
  const std::string summary = inspectFile(result);
  CHECK_THAT(summary, Catch::Contains("schema graintwin.simulation-result version 1") &&
                          Catch::Contains("angle_of_repose_deg = 33.25 deg"));
  writeText(dir / "plain.h5", "");
  CHECK_THROWS_WITH(inspectFile((dir / "plain.h5").string()), Catch::Contains("not an HDF5 file"));
  fs::remove_all(dir);
}

// ---- review of the ingest's errors -------------------------------------------------------------

namespace {

// A copy of `record` at `path` changed by `change` (given the file opened read-write).
template <typename Change>
void damagedCopy(const std::string& record, const std::string& path, Change&& change) {
  fs::copy_file(record, path, fs::copy_options::overwrite_existing);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(file >= 0);
  change(file);
  H5Fclose(file);
}

// Writes a scalar variable-length string attribute `name` = `value` on `object`.
void writeTextAttribute(hid_t object, const char* name, const char* value) {
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t text = H5Tcopy(H5T_C_S1);
  H5Tset_size(text, H5T_VARIABLE);
  const hid_t a = H5Acreate2(object, name, text, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, text, &value);
  H5Aclose(a);
  H5Tclose(text);
  H5Sclose(scalar);
}

// Replaces parent/name by an empty 1-D float64 dataset with a unit.
void emptyDataset(hid_t file, const char* parent, const char* name) {
  const hid_t group = H5Gopen2(file, parent, H5P_DEFAULT);
  REQUIRE(H5Ldelete(group, name, H5P_DEFAULT) >= 0);
  const hsize_t zero = 0;
  const hid_t space = H5Screate_simple(1, &zero, nullptr);
  const hid_t set =
      H5Dcreate2(group, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  writeTextAttribute(set, "unit", "N");
  H5Dclose(set);
  H5Sclose(space);
  H5Gclose(group);
}

}  // namespace

TEST_CASE("damaged records are input errors naming the object, never a crash", "[record][errors]") {
  const fs::path dir = freshDir("damaged");
  makeExperiment(dir);
  const std::string record = (dir / "record.h5").string();
  ingestExperiment(dir.string(), record);
  const std::string path = (dir / "damaged.h5").string();

  // A series' value shorter than its time (describeRecord would read value[0]).
  for (const char* parent : {"observables/force_time", "signals/platform_force"}) {
    damagedCopy(record, path, [&](hid_t file) { emptyDataset(file, parent, "value"); });
    const auto e = inputErrorOf([&] { inspectFile(path); });
    CHECK(e.location().file == path);
    CHECK(e.location().key == "/" + std::string(parent) + "/value");
    CHECK_THAT(e.detail(),
               Catch::Contains("expected as many values as times") && Catch::Contains("found 0"));
  }

  // A 3-element float64 attribute where one number is read.
  damagedCopy(record, path, [](hid_t file) {
    const hid_t events = H5Gopen2(file, "events", H5P_DEFAULT);
    const hsize_t three = 3;
    const double values[3] = {1, 2, 3};
    const hid_t space = H5Screate_simple(1, &three, nullptr);
    const hid_t a = H5Acreate2(events, "zz_array", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, values);
    H5Aclose(a);
    H5Sclose(space);
    H5Gclose(events);
  });
  auto e = inputErrorOf([&] { inspectFile(path); });
  CHECK(e.location().file == path);
  CHECK(e.location().key == "/events");
  CHECK_THAT(e.detail(),
             Catch::Contains("attribute 'zz_array': expected a number, found 3 elements"));

  // schema_version stored as a string, then as two integers.
  damagedCopy(record, path, [](hid_t file) {
    H5Adelete(file, "schema_version");
    writeTextAttribute(file, "schema_version", "1");
  });
  e = inputErrorOf([&] { readRecord(path); });
  CHECK(e.location().file == path);
  CHECK(e.location().key == "/");
  CHECK_THAT(e.detail(), Catch::Contains("attribute 'schema_version': expected an integer"));
  damagedCopy(record, path, [](hid_t file) {
    H5Adelete(file, "schema_version");
    const hsize_t two = 2;
    const long long versions[2] = {1, 1};
    const hid_t space = H5Screate_simple(1, &two, nullptr);
    const hid_t a =
        H5Acreate2(file, "schema_version", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, versions);
    H5Aclose(a);
    H5Sclose(space);
  });
  CHECK_THAT(inputErrorOf([&] { inspectFile(path); }).detail(),
             Catch::Contains("expected an integer, found 2 elements"));

  // A 2 x 2 dataset among the scalar observables.
  damagedCopy(record, path, [](hid_t file) {
    const hid_t observables = H5Gopen2(file, "observables", H5P_DEFAULT);
    const hsize_t dims[2] = {2, 2};
    const double values[4] = {1, 2, 3, 4};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t set = H5Dcreate2(observables, "zzz", H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
    H5Dclose(set);
    H5Sclose(space);
    H5Gclose(observables);
  });
  e = inputErrorOf([&] { readRecord(path); });
  CHECK(e.location().file == path);
  CHECK(e.location().key == "/observables/zzz");
  CHECK_THAT(e.detail(), Catch::Contains("expected a scalar dataset, found 4 elements"));
  fs::remove_all(dir);
}

TEST_CASE("frames are checked when they are not embedded", "[record][errors]") {
  const fs::path dir = freshDir("noembed");
  makeExperiment(dir);
  writeText(dir / "manifest.toml", std::string(kManifest) + "[record]\nembed_frames = false\n");
  const std::string output = (dir / "record.h5").string();
  CHECK_FALSE(ingestExperiment(dir.string(), output).frames.pixels_embedded);
  fs::remove(output);

  const std::string png = readText(dir / "frames" / "f_001.png");
  writeText(dir / "frames" / "f_001.png", png.substr(0, png.size() / 2));  // truncated
  auto e = inputErrorOf([&] { ingestExperiment(dir.string(), output); });
  CHECK(e.location().file == (dir / "frames" / "f_001.png").string());
  CHECK_THAT(e.detail(), Catch::Contains("cannot decode the image"));
  CHECK_FALSE(fs::exists(output));

  for (int k = 0; k < 3; ++k)  // whole frames, but not the manifest's 32 x 24
    cv::imwrite((dir / "frames" / ("f_00" + std::to_string(k) + ".png")).string(),
                cv::Mat(12, 16, CV_8UC3, cv::Scalar::all(7)));
  e = inputErrorOf([&] { ingestExperiment(dir.string(), output); });
  CHECK(e.location().key == "camera.resolution_px");
  CHECK_THAT(e.detail(), Catch::Contains("the frame is 16 x 12 px but the manifest says 32 x 24"));
  CHECK_FALSE(fs::exists(output));
  fs::remove_all(dir);
}

TEST_CASE("release_time_s and release_frame must agree", "[record][errors]") {
  const fs::path dir = freshDir("release");
  makeExperiment(dir);  // 250 fps, frames 0..2: frame 2 is at 0.008 s
  const std::string output = (dir / "record.h5").string();
  writeText(dir / "manifest.toml",
            std::string(kManifest) + "release_frame = 2\nrelease_time_s = 1.0\n");
  const auto e = inputErrorOf([&] { buildRecord(dir.string()); });
  CHECK(e.location().file == (dir / "manifest.toml").string());
  CHECK(e.location().key == "events.release_time_s");
  CHECK_THAT(e.detail(), Catch::Contains("events.release_time_s = 1 s") &&
                             Catch::Contains("events.release_frame = 2") &&
                             Catch::Contains("0.008 s"));
  // Within half a frame period (0.002 s): accepted, the stated time kept.
  writeText(dir / "manifest.toml",
            std::string(kManifest) + "release_frame = 2\nrelease_time_s = 0.0095\n");
  const auto r = buildRecord(dir.string());
  CHECK(r.events.at("release_time_s") == 0.0095);
  CHECK(r.events.at("release_frame") == 2);
  fs::remove_all(dir);
}

TEST_CASE("unusable paths are input errors naming the key or the argument", "[record][errors]") {
  const fs::path dir = freshDir("paths");
  makeExperiment(dir);
  auto e = inputErrorOf([&] { ingestExperiment(dir.string(), ""); });
  CHECK(e.location().key == "-o");
  CHECK_THAT(e.detail(), Catch::Contains("expected an output file name"));

  const std::string manifest = kManifest;
  auto withCsv = [&](const std::string& name) {
    std::string text = manifest;
    text.replace(text.find("\"cell.csv\""), 10, "\"" + name + "\"");
    writeText(dir / "manifest.toml", text);
  };
  fs::create_symlink("loop.csv", dir / "loop.csv");  // a link to itself
  withCsv("loop.csv");
  e = inputErrorOf([&] { buildRecord(dir.string()); });
  CHECK(e.location().key == "files.load_cell_csv");
  CHECK_THAT(e.detail(), Catch::Contains("cannot access") && Catch::Contains("loop.csv"));
  withCsv(std::string(300, 'a'));
  e = inputErrorOf([&] { buildRecord(dir.string()); });
  CHECK(e.location().key == "files.load_cell_csv");
  CHECK_THAT(e.detail(), Catch::Contains("cannot access"));

  writeText(dir / "manifest.toml", manifest);
  fs::remove(dir / "frames" / "f_000.png");
  fs::create_symlink("f_000.png", dir / "frames" / "f_000.png");
  e = inputErrorOf([&] { buildRecord(dir.string()); });
  CHECK(e.location().key == "files.frames");
  CHECK_THAT(e.detail(), Catch::Contains("cannot access") && Catch::Contains("f_000.png"));

  const std::string long_dir = (dir / std::string(300, 'd')).string();
  e = inputErrorOf([&] { buildRecord(long_dir); });
  CHECK(e.location().file == long_dir);
  CHECK_THAT(e.detail(), Catch::Contains("cannot access"));
  fs::remove_all(dir);
}

TEST_CASE("an output that cannot be created or is an input is refused", "[record][errors]") {
  const fs::path dir = freshDir("outputs");
  makeExperiment(dir);
  if (fs::is_directory("/proc")) {  // no file can be created there, not even by root
    const auto e = inputErrorOf([&] { ingestExperiment(dir.string(), "/proc/graintwin-x.h5"); });
    CHECK(e.location().file == "/proc/graintwin-x.h5");
    CHECK(e.location().key == "-o");
    CHECK_THAT(e.detail(), Catch::Contains("cannot create the output file in /proc"));
  }
  for (const char* input : {"manifest.toml", "cell.csv", "frames/f_001.png"}) {
    const std::string before = readText(dir / input);
    const std::string output = (dir / input).string();
    const auto e = inputErrorOf([&] { ingestExperiment(dir.string(), output); });
    CHECK(e.location().key == "-o");
    CHECK_THAT(e.detail(), Catch::Contains("the output is the input file"));
    CHECK(readText(dir / input) == before);
  }
  CHECK(noTemporaryFiles(dir));
  fs::remove_all(dir);
}

TEST_CASE("a gate timestamp outside the recording is reported as written", "[record][errors]") {
  const fs::path dir = freshDir("gate-timestamp");
  makeIsoExperiment(dir, "2026-03-01T10:00:10.000+01:00");  // 4.001 s after the last sample
  const auto e = inputErrorOf([&] { buildRecord(dir.string()); });
  CHECK(e.location().file == (dir / "manifest.toml").string());
  CHECK(e.location().key == "events.gate_open_timestamp");
  CHECK_THAT(e.detail(), Catch::Contains("'2026-03-01T10:00:10.000+01:00'") &&
                             Catch::Contains("4.001 s after the last load-cell timestamp"));
  makeIsoExperiment(dir, "2026-03-01T08:59:59Z");
  CHECK_THAT(inputErrorOf([&] { buildRecord(dir.string()); }).detail(),
             Catch::Contains("1 s before the first load-cell timestamp"));
  fs::remove_all(dir);
}

// ---- second review: extents the file cannot hold, objects that do not open ---------------------

namespace {

// Replaces parent/name by a chunked dataset of `type` (extendible in every dimension) holding
// `rank` dimensions of 1 element written, then extended to `dims` without writing more.
void hugeDataset(hid_t file, const char* parent, const char* name, hid_t type, int rank,
                 const hsize_t* dims) {
  const hid_t group = H5Gopen2(file, parent, H5P_DEFAULT);
  REQUIRE(group >= 0);
  REQUIRE(H5Ldelete(group, name, H5P_DEFAULT) >= 0);
  std::vector<hsize_t> one(rank, 1), unlimited(rank, H5S_UNLIMITED);
  const hid_t space = H5Screate_simple(rank, one.data(), unlimited.data());
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, rank, one.data());
  const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  REQUIRE(set >= 0);
  REQUIRE(H5Dset_extent(set, dims) >= 0);
  writeTextAttribute(set, "unit", "s");
  H5Dclose(set);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Gclose(group);
}

}  // namespace

TEST_CASE("a dataset claiming more than the file holds is an input error, not bad_alloc",
          "[record][errors]") {
  const fs::path dir = freshDir("huge");
  makeExperiment(dir);
  const std::string record = (dir / "record.h5").string();
  ingestExperiment(dir.string(), record);
  const std::string path = (dir / "damaged.h5").string();
  const auto refused = [&](const std::function<void()>& read, const std::string& key) {
    const auto e = inputErrorOf(read);
    CHECK(e.location().file == path);
    CHECK(e.location().key == key);
    CHECK_THAT(e.detail(), Catch::Contains("claims") && Catch::Contains("but stores"));
  };

  const hsize_t huge = hsize_t{1} << 40;  // 8 TiB of doubles in a file of a few hundred KiB
  damagedCopy(record, path, [&](hid_t file) {
    hugeDataset(file, "signals/platform_force", "time", H5T_IEEE_F64LE, 1, &huge);
  });
  refused([&] { readRecord(path); }, "/signals/platform_force/time");

  damagedCopy(record, path, [&](hid_t file) {
    const hid_t text = H5Tcopy(H5T_C_S1);
    H5Tset_size(text, H5T_VARIABLE);
    hugeDataset(file, "quality", "repairs", text, 1, &huge);
    H5Tclose(text);
  });
  refused([&] { readRecord(path); }, "/quality/repairs");

  damagedCopy(record, path, [&](hid_t file) {  // file_bytes is extendible already
    const hid_t set = H5Dopen2(file, "raw/load_cell/file_bytes", H5P_DEFAULT);
    REQUIRE(H5Dset_extent(set, &huge) >= 0);
    H5Dclose(set);
  });
  refused([&] { readEmbeddedLoadCellFile(path); }, "/raw/load_cell/file_bytes");

  // A frame of 2^32 x 2^32 x 3 16-bit pixels: the product overflows 64 bits.
  const hsize_t overflowing[4] = {1, hsize_t{1} << 32, hsize_t{1} << 32, 3};
  damagedCopy(record, path, [&](hid_t file) {
    hugeDataset(file, "frames", "pixels", H5T_STD_U16LE, 4, overflowing);
  });
  refused([&] { readEmbeddedFrame(path, 0); }, "/frames/pixels");
  CHECK_THAT(inputErrorOf([&] { readEmbeddedFrame(path, 0); }).detail(),
             Catch::Contains("more bytes than 64 bits count"));
  // Large but countable.
  const hsize_t large[4] = {1, 1 << 20, 1 << 20, 3};
  damagedCopy(record, path,
              [&](hid_t file) { hugeDataset(file, "frames", "pixels", H5T_STD_U8LE, 4, large); });
  refused([&] { readEmbeddedFrame(path, 0); }, "/frames/pixels");

  // The valid record still reads in full.
  CHECK(readRecord(record).load_cell.force.time.size() == 6000);
  CHECK(readEmbeddedFrame(record, 2).size() == 24 * 32 * 3);
  fs::remove_all(dir);
}

TEST_CASE("a group that exists but does not open is an input error naming it", "[record][errors]") {
  const fs::path dir = freshDir("dangling");
  makeExperiment(dir);
  const std::string record = (dir / "record.h5").string();
  ingestExperiment(dir.string(), record);
  const std::string path = (dir / "damaged.h5").string();
  // /signals/platform_force a soft link to nothing: the link exists, the group does not open.
  damagedCopy(record, path, [](hid_t file) {
    REQUIRE(H5Ldelete(file, "signals/platform_force", H5P_DEFAULT) >= 0);
    REQUIRE(H5Lcreate_soft("/nowhere", file, "signals/platform_force", H5P_DEFAULT, H5P_DEFAULT) >=
            0);
  });
  const auto e = inputErrorOf([&] { readRecord(path); });
  CHECK(e.location().file == path);
  CHECK(e.location().key == "/signals/platform_force");
  CHECK_THAT(e.detail(), Catch::Contains("expected a group"));
  fs::remove_all(dir);
}

TEST_CASE("a record keeps its folder absolute and relative to itself, older ones read alike",
          "[record]") {
  const fs::path dir = freshDir("paths");
  fs::create_directories(dir / "recording");
  makeExperiment(dir / "recording");
  fs::create_directories(dir / "records");
  const std::string record = (dir / "records" / "r.h5").string();
  ingestExperiment((dir / "recording").string(), record);
  ExperimentRecord r = readRecord(record);
  CHECK(r.source_directory_absolute == fs::weakly_canonical(dir / "recording").string());
  CHECK(r.source_directory_from_record == "../recording");
  CHECK(r.frames.numbers == std::vector<long long>{0, 1, 2});

  // A record written before the paths and the frame numbers were stored.
  {
    const hid_t file = H5Fopen(record.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    H5Adelete_by_name(file, "experiment", "source_directory_absolute", H5P_DEFAULT);
    H5Adelete_by_name(file, "experiment", "source_directory_from_record", H5P_DEFAULT);
    H5Ldelete(file, "frames/numbers", H5P_DEFAULT);
    H5Ldelete(file, "frames/missing", H5P_DEFAULT);
    H5Adelete_by_name(file, "frames", "first_number", H5P_DEFAULT);
    H5Fclose(file);
  }
  r = readRecord(record);
  CHECK(r.source_directory_absolute.empty());
  CHECK(r.source_directory_from_record.empty());
  CHECK(r.frames.numbers == std::vector<long long>{0, 1, 2});  // from the file names
  CHECK(r.frames.first_number == 0);
  fs::remove_all(dir);
}
