// ingest's recording checks as the twin meets them (ingest/frames.h): a gap in the frames, a
// declared gap and its frame times, a truncated frame, the stated frame count, on the bundled
// slump-small example copied into a scratch folder; and a record opened from another current
// directory (or moved with its recording) that still finds its background frame.
#include <catch2/catch.hpp>

#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "../input_error_of.h"
#include "graintwin/ingest/experiment.h"
#include "graintwin/twin/experiment_source.h"
#include "graintwin/twin/pile_vision.h"
#include "graintwin/twin/twin_run.h"

using namespace graintwin;
using graintwin::testing::inputErrorOf;
namespace fs = std::filesystem;

namespace {

const fs::path kExample =
    fs::path(GRAINTWIN_SOURCE_DIR) / "datasets/examples/slump-small-synthetic";

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("graintwin-test-recording-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

// A copy of the bundled example (14 frames 0..13 at 10 fps, release frame 3, background.png).
fs::path exampleCopy(const std::string& name) {
  const fs::path dir = scratch(name);
  fs::copy(kExample, dir, fs::copy_options::recursive);
  return dir;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Adds `lines` to the manifest's [files] table.
void addToFiles(const fs::path& dir, const std::string& lines) {
  const std::string pattern = "frames = \"frames/frame_%04d.png\"\n";
  std::string text = readText(dir / "manifest.toml");
  const size_t at = text.find(pattern);
  REQUIRE(at != std::string::npos);
  text.insert(at + pattern.size(), lines);
  writeText(dir / "manifest.toml", text);
}

bool contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& line : lines)
    if (line.find(part) != std::string::npos) return true;
  return false;
}

// Runs the enclosing scope in `dir` as the current directory.
struct CurrentDirectory {
  fs::path before = fs::current_path();
  explicit CurrentDirectory(const fs::path& dir) { fs::current_path(dir); }
  ~CurrentDirectory() { fs::current_path(before); }
};

}  // namespace

TEST_CASE("a gap in the frames is refused by ingest and the twin alike", "[twin][recording]") {
  const fs::path dir = exampleCopy("gap");
  fs::remove(dir / "frames/frame_0007.png");
  const InputError ingest_error = inputErrorOf([&] { ingest::buildRecord(dir.string()); });
  const InputError twin_error = inputErrorOf([&] { twin::openExperiment(dir.string()); });
  for (const InputError* e : {&ingest_error, &twin_error}) {
    CHECK(e->location().file == (dir / "manifest.toml").string());
    CHECK(e->location().key == "files.frames");
    CHECK_THAT(e->detail(), Catch::Contains("1 frame is missing from the recording: "
                                            "frames/frame_0007.png (frame 7)") &&
                                Catch::Contains("files.missing_frames"));
  }
  CHECK(std::string(ingest_error.what()) == twin_error.what());
  fs::remove(dir / "frames/frame_0008.png");
  fs::remove(dir / "frames/frame_0009.png");
  CHECK_THAT(inputErrorOf([&] { ingest::buildRecord(dir.string()); }).detail(),
             Catch::Contains("3 frames are missing") &&
                 Catch::Contains("frames/frame_0007.png .. frames/frame_0009.png (frames 7-9)"));
}

TEST_CASE("a declared gap is a warning and the later frames keep their times",
          "[twin][recording]") {
  const fs::path dir = exampleCopy("declared");
  fs::remove(dir / "frames/frame_0007.png");
  addToFiles(dir, "missing_frames = [7]\n");
  const ingest::ExperimentRecord r = ingest::buildRecord(dir.string());
  REQUIRE(r.frames.files.size() == 13);
  CHECK(r.frames.files[7] == "frames/frame_0008.png");
  CHECK(r.frames.numbers[7] == 8);
  CHECK(r.frames.missing == std::vector<long long>{7});
  CHECK(contains(r.warnings, "frames/frame_0007.png (frame 7)"));

  const std::string record = (dir.parent_path() / "declared.h5").string();
  ingest::ingestExperiment(dir.string(), record);
  for (const std::string& source : {dir.string(), record}) {
    const twin::ExperimentSource e = twin::openExperiment(source);
    INFO(source);
    REQUIRE(e.frameCount() == 13);
    CHECK(e.frameTime(6) == Approx(0.6));
    CHECK(e.frameTime(7) == Approx(0.8));  // frame 8: 8 / 10 fps, not 7 / 10
    CHECK(e.frameTime(12) == Approx(1.3));
    CHECK_FALSE(e.frameIndexAt(7));
    CHECK(e.frameIndexAt(8) == std::optional<size_t>(7));
    CHECK(contains(e.warnings,
                   "1 frame is missing from the recording, as files.missing_frames "
                   "says: frames/frame_0007.png (frame 7)"));
    const twin::ReleaseFrame release = twin::findReleaseFrame(e);
    CHECK(release.frame == 3);
    CHECK(release.time == Approx(0.3));
    // The pile at rest is the last frame, 13, at 1.3 s: not the frame before the gap.
    CHECK(e.frameName(e.frameCount() - 1) == "frames/frame_0013.png");
  }

  // A frame declared missing that is there contradicts the manifest.
  fs::copy_file(kExample / "frames/frame_0007.png", dir / "frames/frame_0007.png");
  const InputError e = inputErrorOf([&] { twin::openExperiment(dir.string()); });
  CHECK(e.location().key == "files.missing_frames");
  CHECK_THAT(e.detail(), Catch::Contains("frame 7 is declared missing but "
                                         "frames/frame_0007.png exists"));
}

TEST_CASE("a truncated frame is refused by ingest and the twin with the same message",
          "[twin][recording]") {
  const fs::path dir = exampleCopy("truncated");
  const fs::path frame = dir / "frames/frame_0012.png";
  const std::string png = readText(frame);
  writeText(frame, png.substr(0, png.size() / 2));
  const std::string record = (dir.parent_path() / "truncated.h5").string();
  const InputError ingest_error =
      inputErrorOf([&] { ingest::ingestExperiment(dir.string(), record); });
  const InputError twin_error = inputErrorOf([&] { twin::openExperiment(dir.string()); });
  CHECK(ingest_error.location().file == frame.string());
  CHECK_THAT(ingest_error.detail(), Catch::Contains("cannot decode the image"));
  CHECK(std::string(ingest_error.what()) == twin_error.what());
  CHECK_FALSE(fs::exists(record));
}

TEST_CASE("the stated frame count is checked", "[twin][recording]") {
  const fs::path dir = exampleCopy("count");
  // make-synthetic states the count of the frames it wrote, so the example catches a lost
  // last frame (below).
  REQUIRE_THAT(readText(dir / "manifest.toml"), Catch::Contains("\nframe_count = 14\n"));
  CHECK(twin::openExperiment(dir.string()).frameCount() == 14);

  const std::string manifest = readText(dir / "manifest.toml");
  writeText(dir / "manifest.toml",
            std::regex_replace(manifest, std::regex("frame_count = 14"), "frame_count = 16"));
  InputError e = inputErrorOf([&] { twin::openExperiment(dir.string()); });
  CHECK(e.location().key == "files.frame_count");
  CHECK_THAT(e.detail(), Catch::Contains("2 frames are missing from the recording: "
                                         "frames/frame_0014.png .. frames/frame_0015.png"));

  writeText(dir / "manifest.toml",
            std::regex_replace(manifest, std::regex("frame_count = 14"), "frame_count = 12"));
  e = inputErrorOf([&] { ingest::buildRecord(dir.string()); });
  CHECK(e.location().key == "files.frame_count");
  CHECK_THAT(e.detail(), Catch::Contains("files.frame_count = 12 but the recording has 14 frames "
                                         "(frames/frame_0000.png to frames/frame_0013.png)"));

  writeText(dir / "manifest.toml", manifest);  // 14 stated, the last one deleted
  fs::remove(dir / "frames/frame_0013.png");
  e = inputErrorOf([&] { twin::openExperiment(dir.string()); });
  CHECK(e.location().key == "files.frame_count");
  CHECK_THAT(e.detail(), Catch::Contains("frames/frame_0013.png (frame 13)"));
}

TEST_CASE("a record finds its background from another directory and when moved with it",
          "[twin][recording]") {
  const fs::path base = scratch("moved");
  fs::create_directories(base / "records");
  fs::copy(kExample, base / "slump", fs::copy_options::recursive);
  {
    CurrentDirectory here(base);  // source_directory is stored as given: "slump"
    ingest::ingestExperiment("slump", "records/slump.h5");
  }
  const auto background = [](const fs::path& root) {
    return "background subtraction with " +
           (fs::weakly_canonical(root) / "slump/frames/background.png").string();
  };
  {
    CurrentDirectory elsewhere(fs::temp_directory_path());
    const twin::ExperimentSource e = twin::openExperiment((base / "records/slump.h5").string());
    CHECK(e.segmentation.method == background(base));
    CHECK_FALSE(e.background.empty());
    CHECK(e.warnings.empty());
  }
  // Moved, recording and record together: the absolute path is stale, the path relative to the
  // record still holds.
  const fs::path moved = base.parent_path() / "moved-again";
  fs::remove_all(moved);
  fs::rename(base, moved);
  {
    CurrentDirectory elsewhere(fs::temp_directory_path());
    const twin::ExperimentSource e = twin::openExperiment((moved / "records/slump.h5").string());
    CHECK(e.segmentation.method ==
          "background subtraction with " + (moved / "slump/frames/background.png").string());
    CHECK_THAT(e.segmentation.reason, Catch::Contains("SHA-256 as ingested"));
  }
  // Lost: the twin falls back to the Otsu threshold and says so.
  fs::remove(moved / "slump/frames/background.png");
  const twin::ExperimentSource e = twin::openExperiment((moved / "records/slump.h5").string());
  CHECK(e.segmentation.method == "Otsu threshold");
  CHECK(e.background.empty());
  CHECK(contains(e.warnings,
                 "was ingested with the background frame "
                 "frames/background.png, which was not found"));
}

TEST_CASE("a record from before the absolute path is found relative to itself",
          "[twin][recording]") {
  const fs::path base = scratch("old-record");
  fs::create_directories(base);
  fs::copy(kExample, base / "slump", fs::copy_options::recursive);
  {
    CurrentDirectory here(base);  // the record beside the folder, as `ingest slump -o slump.h5`
    ingest::ingestExperiment("slump", "slump.h5");
  }
  const std::string record = (base / "slump.h5").string();
  {
    const hid_t file = H5Fopen(record.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    for (const char* name : {"source_directory_absolute", "source_directory_from_record"})
      CHECK(H5Adelete_by_name(file, "experiment", name, H5P_DEFAULT) >= 0);
    H5Fclose(file);
  }
  CurrentDirectory elsewhere(fs::temp_directory_path());
  const twin::ExperimentSource e = twin::openExperiment(record);
  CHECK(e.folder == (base / "slump").string());
  CHECK(e.segmentation.method ==
        "background subtraction with " + (base / "slump/frames/background.png").string());
  CHECK(e.warnings.empty());
}

TEST_CASE("a record twinned from another directory gives the metrics of its own directory",
          "[twin][recording][slow]") {
  const fs::path base = scratch("twin-cwd");
  fs::create_directories(base / "records");
  fs::copy(kExample, base / "slump", fs::copy_options::recursive);
  const std::string record = (base / "records/slump.h5").string();
  const auto twinFrom = [&](const fs::path& cwd, const std::string& out) {
    CurrentDirectory here(cwd);
    twin::TwinOptions o;
    o.experiment = record;
    o.output = (base / out).string();
    o.threads = 1;
    o.figure_frames = 1;
    o.rigs_dir = GRAINTWIN_SOURCE_DIR "/datasets/rigs";
    twin::runTwin(o);
    std::ifstream in(base / out / "metrics.json");
    return nlohmann::json::parse(in);
  };
  {
    CurrentDirectory here(base);
    ingest::ingestExperiment("slump", record);
  }
  const nlohmann::json own = twinFrom(base, "own");
  const nlohmann::json other = twinFrom(fs::temp_directory_path(), "other");
  const std::string expected =
      "background subtraction with " +
      (fs::weakly_canonical(base) / "slump/frames/background.png").string();
  for (const nlohmann::json* j : {&own, &other}) {
    CHECK((*j)["experiment"]["segmentation"]["method"] == expected);
    CHECK((*j)["simulation"]["segmentation"]["method"] ==
          "background subtraction with the rendered empty rig");
  }
  CHECK_THAT(readText(base / "other/report.html"),
             Catch::Contains("<td>segmentation</td><td><code>" + expected));
  CHECK(own["metrics"] == other["metrics"]);
  CHECK(own["warnings"] == other["warnings"]);
  REQUIRE(own["metrics"].contains("profile_rmse_mm"));
  std::printf("profile_rmse from the record's directory %s, from elsewhere %s\n",
              own["metrics"]["profile_rmse_mm"].dump().c_str(),
              other["metrics"]["profile_rmse_mm"].dump().c_str());
}
