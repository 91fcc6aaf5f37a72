// Frame numbering (ingest/frames.h): file names to numbers, the manifest's frame_count and
// missing_frames keys, the checks of a numbering; and inspect of a file that is not there.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../input_error_of.h"
#include "graintwin/ingest/frames.h"
#include "graintwin/ingest/manifest.h"
#include "graintwin/ingest/record.h"

using namespace graintwin;
using namespace graintwin::ingest;
using graintwin::testing::inputErrorOf;
namespace fs = std::filesystem;

namespace {

ExperimentManifest slumpManifest(const std::string& files) {
  return parseManifest(
      "schema_version = 1\n[experiment]\nid = \"t\"\ndate = \"2026-12-14\"\n[rig]\n"
      "type = \"slump\"\n[rig.tube]\ninner_diameter_mm = 40\n[rig.fill]\nheight_mm = 80\n"
      "[rig.release]\ntype = \"swing_arm\"\n[rig.base]\ndiameter_mm = 100\n[material]\nname = "
      "\"coal\"\n[camera]\nfps = 10\n"
      "resolution_px = [40, 30]\nmm_per_px = 0.5\n[files]\nframes = \"frames/f_%03d.png\"\n" +
          files,
      "m.toml");
}

std::vector<long long> range(long long a, long long b) {
  std::vector<long long> out;
  for (long long k = a; k <= b; ++k) out.push_back(k);
  return out;
}

}  // namespace

TEST_CASE("frame numbers are read back from the names the pattern prints", "[frames]") {
  CHECK(frameNumberOf("frames/f_%03d.png", "frames/f_007.png") == std::optional<long long>(7));
  CHECK(frameNumberOf("frames/f_%03d.png", "frames/f_1234.png") == std::optional<long long>(1234));
  CHECK_FALSE(frameNumberOf("frames/f_%03d.png", "frames/f_07.png"));  // printed as f_007
  CHECK_FALSE(frameNumberOf("frames/f_%03d.png", "frames/f_0007.png"));
  CHECK_FALSE(frameNumberOf("frames/f_%03d.png", "frames/g_007.png"));
  CHECK(frameNumberOf("cam2/%d.tif", "cam2/12.tif") == std::optional<long long>(12));
  CHECK(frameNumberOf("run7_%05d.png", "run7_00042.png") == std::optional<long long>(42));
}

TEST_CASE("a numbering without gaps passes, gaps and counts are checked", "[frames]") {
  FrameNumbering n = checkFrameNumbering(slumpManifest(""), range(0, 9), "m.toml");
  CHECK(n.first == 0);
  CHECK(n.numbers == range(0, 9));
  n = checkFrameNumbering(slumpManifest(""), range(1, 5), "m.toml");
  CHECK(n.first == 1);  // 0 or 1, whichever exists

  std::vector<long long> gap = range(0, 9);
  gap.erase(gap.begin() + 4);
  InputError e = inputErrorOf([&] { checkFrameNumbering(slumpManifest(""), gap, "m.toml"); });
  CHECK(e.location().file == "m.toml");
  CHECK(e.location().key == "files.frames");
  CHECK_THAT(e.detail(), Catch::Contains("frames/f_004.png (frame 4)"));

  n = checkFrameNumbering(slumpManifest("missing_frames = [4]\nframe_count = 10\n"), gap, "m.toml");
  CHECK(n.missing == std::vector<long long>{4});
  CHECK(missingFramesWarning("frames/f_%03d.png", n) ==
        "1 frame is missing from the recording, as files.missing_frames says: frames/f_004.png "
        "(frame 4); the other frames keep their times (frame number - 0) / fps");
  // The last frames declared missing: the count says where the recording ends.
  n = checkFrameNumbering(slumpManifest("missing_frames = [10, 11]\nframe_count = 12\n"),
                          range(0, 9), "m.toml");
  CHECK(n.numbers == range(0, 9));
  // first_frame: the frames before it are not part of the recording.
  n = checkFrameNumbering(slumpManifest("first_frame = 3\nframe_count = 7\n"), range(0, 9),
                          "m.toml");
  CHECK(n.numbers == range(3, 9));

  e = inputErrorOf([&] {
    checkFrameNumbering(slumpManifest("missing_frames = [12]\nframe_count = 12\n"), range(0, 9),
                        "m.toml");
  });
  CHECK(e.location().key == "files.missing_frames");
  CHECK_THAT(e.detail(), Catch::Contains("after the last frame 11"));
  // A stray file far beyond the recording: one run named, its size counted.
  std::vector<long long> stray = range(0, 9);
  stray.push_back(5000000);
  e = inputErrorOf([&] { checkFrameNumbering(slumpManifest(""), stray, "m.toml"); });
  CHECK_THAT(e.detail(), Catch::Contains("4999990 frames are missing from the recording: "
                                         "frames/f_010.png .. frames/f_4999999.png "
                                         "(frames 10-4999999)"));
  e = inputErrorOf([] { checkFrameNumbering(slumpManifest(""), {}, "m.toml"); });
  CHECK_THAT(e.detail(), Catch::Contains("no frame found: frames/f_001.png does not exist"));
}

TEST_CASE("frame_count and missing_frames are validated in the manifest", "[frames][manifest]") {
  const ExperimentManifest m = slumpManifest("frame_count = 14\nmissing_frames = [7, 9]\n");
  CHECK(m.files.frame_count == 14);
  CHECK(m.files.missing_frames == std::vector<long long>{7, 9});
  const auto keyOf = [](const std::string& files) {
    return inputErrorOf([&] { slumpManifest(files); }).location().key;
  };
  CHECK(keyOf("frame_count = 0\n") == "files.frame_count");
  CHECK(keyOf("missing_frames = [7.5]\n") == "files.missing_frames");
  CHECK(keyOf("missing_frames = [-1]\n") == "files.missing_frames");
  CHECK(keyOf("missing_frames = [7, 7]\n") == "files.missing_frames");
  CHECK_THAT(inputErrorOf([] { slumpManifest("missing_frames = [7, 7]\n"); }).detail(),
             Catch::Contains("listed twice"));
}

TEST_CASE("inspect of a file that is missing or unreadable says so", "[record][errors]") {
  const fs::path dir =
      fs::temp_directory_path() / ("graintwin-ingest-inspect-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string missing = (dir / "no-such.h5").string();
  InputError e = inputErrorOf([&] { inspectFile(missing); });
  CHECK(e.location().file == missing);
  CHECK(e.detail() == "the file does not exist");
  CHECK(inputErrorOf([&] { inspectFile(dir.string()); }).detail() ==
        "this is a folder, not an HDF5 file");
  const fs::path locked = dir / "locked.h5";
  std::ofstream(locked) << "x";
  fs::permissions(locked, fs::perms::none);
  if (::access(locked.c_str(), R_OK) != 0) {  // root reads it anyway
    CHECK_THAT(inputErrorOf([&] { inspectFile(locked.string()); }).detail(),
               Catch::StartsWith("the file cannot be read: Permission denied"));
  } else {
    WARN("running as a user who reads files without permission: unreadable case not checked");
  }
  fs::permissions(locked, fs::perms::owner_all);
  CHECK_THAT(inputErrorOf([&] { inspectFile(locked.string()); }).detail(),
             Catch::Contains("not an HDF5 file"));
  fs::remove_all(dir);
}
