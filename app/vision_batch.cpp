#include "vision_batch.h"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"

namespace graintwin::app {
namespace {

namespace fs = std::filesystem;

bool isPattern(const std::string& a) {
  return a.find_first_of("*?[") != std::string::npos;
}

bool isImageName(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp"})
    if (ext == e) return true;
  return false;
}

std::vector<std::string> folderPhotos(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && isImageName(e.path())) out.push_back(e.path().string());
  if (ec) GT_INPUT_ERROR((InputLocation{dir, 0, 0, ""}), "cannot list the folder: " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> patternPhotos(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i)
      if (fs::is_regular_file(g.gl_pathv[i])) out.push_back(g.gl_pathv[i]);
  globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string cell(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return "";
  return j[key].dump();
}

const char* kSummaryColumns[] = {"pile_height_mm",  "base_diameter_mm",    "angle_left_deg",
                                 "angle_right_deg", "angle_of_repose_deg", "angle_fit_stderr_deg"};

std::string summaryRow(const std::string& photo, const nlohmann::json& j) {
  std::ostringstream s;
  s << csvField(photo) << "," << (j.contains("error") ? "refused" : "measured");
  for (const char* key : kSummaryColumns) s << "," << cell(j, key);
  const bool base = j.contains("base") && j["base"].is_object();
  s << "," << (base ? j["base"]["row_px"].dump() : "") << ","
    << (base ? j["base"]["method"].get<std::string>() : "") << ","
    << (base ? j["base"]["confidence"].dump() : "");
  std::string notes;
  if (j.contains("warnings"))
    for (const auto& w : j["warnings"]) notes += (notes.empty() ? "" : "; ") + w.get<std::string>();
  if (j.contains("error")) notes = j["error"].get<std::string>();
  s << "," << csvField(notes) << "\n";
  return s.str();
}

nlohmann::json refusal(const std::string& photo, const std::string& why) {
  nlohmann::json j;
  for (const char* key : kSummaryColumns) j[key] = nullptr;
  j["error"] = why;
  j["source"] = {{"image", photo}};
  return j;
}

}  // namespace

bool isBatch(const std::vector<std::string>& args) {
  return args.size() > 1 || (args.size() == 1 && (isPattern(args[0]) || fs::is_directory(args[0])));
}

std::vector<std::string> batchPhotos(const std::vector<std::string>& args) {
  std::vector<std::string> photos;
  for (const std::string& a : args) {
    std::vector<std::string> found;
    if (fs::is_directory(a))
      found = folderPhotos(a);
    else if (isPattern(a) && !fs::exists(a))
      found = patternPhotos(a);
    else
      found = {a};
    if (found.empty())
      GT_INPUT_ERROR((InputLocation{a, 0, 0, ""}),
                     "no photos (png, jpg, jpeg, tif, tiff, bmp) in this folder or pattern");
    photos.insert(photos.end(), found.begin(), found.end());
  }
  std::map<std::string, std::string> by_name;
  for (const std::string& p : photos) {
    const auto [it, fresh] = by_name.emplace(fs::path(p).stem().string(), p);
    if (!fresh && it->second != p)
      GT_INPUT_ERROR((InputLocation{p, 0, 0, ""}),
                     "has the same name as " + it->second +
                         ": their outputs would overwrite each other; measure them in two batches");
  }
  photos.erase(std::unique(photos.begin(), photos.end()), photos.end());
  return photos;
}

BatchOutputs batchOutputs(const std::string& out_dir, const std::string& photo) {
  const std::string stem = fs::path(photo).stem().string();
  return {(fs::path(out_dir) / (stem + ".json")).string(),
          (fs::path(out_dir) / (stem + "_overlay.png")).string()};
}

int runBatch(
    const std::vector<std::string>& photos, const std::string& out_dir,
    const std::function<nlohmann::json(const std::string&, const BatchOutputs&)>& measure) {
  const int n = static_cast<int>(photos.size());
  std::vector<nlohmann::json> results(n);
  std::vector<std::string> failures(n);
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < n; ++i) {
    const BatchOutputs out = batchOutputs(out_dir, photos[i]);
    try {
      results[i] = measure(photos[i], out);
    } catch (const InputError& e) {
      results[i] = refusal(photos[i], e.what());
    } catch (const std::exception& e) {
      failures[i] = e.what();
      results[i] = refusal(photos[i], e.what());
    }
    try {  // nothing may leave the parallel loop
      writeFileAtomically(out.json, results[i].dump(2) + "\n");
    } catch (const std::exception& e) {
      failures[i] = e.what();
    }
  }
  std::string csv =
      "image,status,pile_height_mm,base_diameter_mm,angle_left_deg,angle_right_deg,"
      "angle_of_repose_deg,angle_fit_stderr_deg,base_row_px,base_method,base_confidence,notes\n";
  int refused = 0;
  for (int i = 0; i < n; ++i) {
    csv += summaryRow(photos[i], results[i]);
    refused += results[i].contains("error");
  }
  writeFileAtomically((fs::path(out_dir) / "summary.csv").string(), csv);
  for (int i = 0; i < n; ++i)
    if (!failures[i].empty())
      throw Error(photos[i] + ": " + failures[i] + " (every photo's result is in " + out_dir +
                      "/summary.csv)",
                  GT_CODE_LOCATION);
  return refused;
}

}  // namespace graintwin::app
