#include "vision_bench.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/pile_image.h"

extern char** environ;

namespace graintwin::app {
namespace {

constexpr double kPxPerMm = 8;  // the drawn photo's scale

// A 50 mm, 32 deg pile on a dark plate as dark as it, a bright backdrop with a 30 % light
// gradient and noise (4 grey levels); with `pile` false the empty rig.
cv::Mat drawnPhoto(bool pile) {
  const int w = 1920, h = 1080, base = 820;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar::all(215));
  cv::rectangle(img, cv::Point(0, base), cv::Point(w - 1, base + 120), cv::Scalar::all(45),
                cv::FILLED);
  if (pile) {
    const double t = std::tan(32 * units::deg), height = 50 * kPxPerMm;
    std::vector<cv::Point> outline;
    for (double x = -height / t; x <= height / t; x += 2) {
      const double bump = 3 * std::sin(x * 0.37) * std::sin(x * 0.05);
      outline.emplace_back(static_cast<int>(w / 2 + x),
                           static_cast<int>(base - std::max(0.0, height - std::abs(x) * t + bump)));
    }
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar::all(45));
  }
  cv::Mat light(h, w, CV_32FC3), noise(h, w, CV_32FC3), f;
  for (int x = 0; x < w; ++x) light.col(x).setTo(cv::Scalar::all(1 - 0.3 * x / w));
  cv::RNG rng(pile ? 1 : 2);
  rng.fill(noise, cv::RNG::NORMAL, 0, 4);
  img.convertTo(f, CV_32FC3);
  f = f.mul(light) + noise;
  f.convertTo(img, CV_8UC3);
  return img;
}

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Timing {
  double cpu = 0, wall_median = 0, wall_min = 0;  // ms
};

Timing time(int n, const std::function<void()>& f) {
  f();  // warm-up
  std::vector<double> wall, cpu;
  for (int i = 0; i < n; ++i) {
    const double c0 = threadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    wall.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(threadCpuMs() - c0);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {cpu[n / 2], wall[n / 2], wall.front()};
}

// Wall ms of running this program with `args` (stdout and stderr to /dev/null).
double startMs(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string self = "/proc/self/exe";
  argv.push_back(self.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&io, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  int status = 0;
  if (rc != 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status))
    throw Error("bench: starting graintwin " + args.front() + " failed", GT_CODE_LOCATION);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void pathLine(std::ostream& out, const char* path, const Timing& t,
              const vision::PileImageResult* r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "case=vision path=%s frame=1920x1080 cpu_ms=%.2f wall_ms_median=%.2f "
                "wall_ms_min=%.2f angles_deg=%.2f/%.2f base=%s\n",
                path, t.cpu, t.wall_median, t.wall_min,
                r ? r->observables.left.angle / units::deg : NAN,
                r ? r->observables.right.angle / units::deg : NAN,
                r ? vision::baseMethodName(r->base.method) : "refused");
  out << buf << std::flush;
}

}  // namespace

void runVisionBench(std::ostream& out, int iterations, int starts) {
  using namespace graintwin::vision;
  const cv::Mat photo = drawnPhoto(true), background = drawnPhoto(false);
  CameraModel cam;
  cam.mapping = PlaneMapping::fromScale(kPxPerMm / units::mm);
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);  // the cost on one core
  PileImageResult r;
  for (const auto& [name, method] : {std::pair{"background", SegmentationMethod::background},
                                     std::pair{"otsu", SegmentationMethod::otsu},
                                     std::pair{"adaptive", SegmentationMethod::adaptive}}) {
    PileImageOptions o;
    o.segmentation.method = method;
    const cv::Mat& bg = method == SegmentationMethod::background ? background : cv::Mat();
    std::string refused;  // a path that cannot measure this photo is timed to its refusal
    const Timing t = time(iterations, [&] {
      try {
        r = measurePileImage(photo, bg, cam, o);
      } catch (const InputError& e) {
        refused = e.what();
      }
    });
    pathLine(out, name, t, refused.empty() ? &r : nullptr);
    if (!refused.empty()) out << "  (" << name << " refuses this photo: " << refused << ")\n";
  }
  cv::setNumThreads(threads);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("graintwin_bench_vision_" + std::to_string(getpid()) + ".png");
  writeImageAtomically(file.string(), photo);
  const std::vector<std::vector<std::string>> commands = {
      {"--help"}, {"vision", "profile", file.string(), "--scale", "8"}};
  for (const auto& args : commands) {
    std::vector<double> ms;
    for (int i = 0; i < starts; ++i) ms.push_back(startMs(args));
    std::sort(ms.begin(), ms.end());
    std::string cmd;
    for (const auto& a : args)
      cmd += (cmd.empty() ? "" : " ") + (a == file.string() ? "PHOTO.png" : a);
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "case=startup command=\"graintwin %s\" runs=%d wall_ms_median=%.1f wall_ms_min=%.1f\n",
        cmd.c_str(), starts, ms[ms.size() / 2], ms.front());
    out << buf << std::flush;
  }
  std::filesystem::remove(file);
}

}  // namespace graintwin::app
