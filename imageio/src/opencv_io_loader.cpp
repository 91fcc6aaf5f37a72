#include "opencv_io_loader.h"

#include <dlfcn.h>

#include <atomic>
#include <filesystem>
#include <mutex>

#include "graintwin/core/error.h"

namespace graintwin::imageio {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> candidates() {
  const std::string name = fs::path(GRAINTWIN_OPENCV_IO_BUILD).filename().string();
  std::vector<std::string> out;
  if (const char* env = std::getenv("GRAINTWIN_OPENCV_IO")) out.push_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back((exe.parent_path().parent_path() / "lib" / "graintwin" / name).string());
    out.push_back((exe.parent_path() / name).string());
  }
  out.push_back(GRAINTWIN_OPENCV_IO_INSTALL);
  out.push_back(GRAINTWIN_OPENCV_IO_BUILD);
  return out;
}

std::atomic<bool> loaded{false};

template <class F>
F symbol(void* lib, const char* name, const std::string& path) {
  void* p = dlsym(lib, name);
  if (!p) throw Error(path + " has no " + name + ": another build's plugin?", GT_CODE_LOCATION);
  return reinterpret_cast<F>(p);
}

OpenCvIo load() {
  std::string tried;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      tried += "\n  " + path + " (not there)";
      continue;
    }
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      tried += "\n  " + path + " (" + dlerror() + ")";
      continue;
    }
    OpenCvIo io;
    io.imdecode = symbol<GtImdecode>(lib, "graintwin_imdecode", path);
    io.imencode = symbol<GtImencode>(lib, "graintwin_imencode", path);
    io.open_reader = symbol<GtOpenVideoReader>(lib, "graintwin_open_video_reader", path);
    io.open_writer = symbol<GtOpenVideoWriter>(lib, "graintwin_open_video_writer", path);
    loaded = true;
    return io;
  }
  throw Error("cannot load graintwin's OpenCV image and video plugin; tried:" + tried +
                  "\n(set GRAINTWIN_OPENCV_IO to its path)",
              GT_CODE_LOCATION);
}

}  // namespace

const OpenCvIo& openCvIo() {
  static std::once_flag once;
  static OpenCvIo io;
  std::call_once(once, [] { io = load(); });
  return io;
}

bool openCvIoWasLoaded() {
  return loaded;
}

}  // namespace graintwin::imageio
