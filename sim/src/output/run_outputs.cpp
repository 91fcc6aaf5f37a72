#include "graintwin/sim/output/run_outputs.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include "graintwin/core/error.h"
#include "graintwin/core/state_hash.h"
#include "graintwin/sim/output/csv_writer.h"

namespace graintwin::sim {

// OUTDIR/snapshots.journal: magic "GTSNAPJ1", the fingerprint (uint64 length, bytes), then
// records: kind (uint32: 1 snapshot, 2 checkpoint mark), payload length (uint64), payload, FNV-1a
// 64 of the payload. A snapshot's payload: step, time, count N, then id, position, velocity,
// angular velocity (N x 3), radius, material; a mark's: step and the number of snapshots before
// it. Each record is flushed as written, so a killed run leaves every record up to the last one
// complete; a damaged tail is ignored (and cut off) on resuming.
namespace {

constexpr char kJournalMagic[8] = {'G', 'T', 'S', 'N', 'A', 'P', 'J', '1'};
constexpr std::uint32_t kSnapshotRecord = 1, kMarkRecord = 2;

template <class T>
void put(std::string& b, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  b.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void putArray(std::string& b, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  b.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// Reads from a payload; false once it runs short.
struct PayloadReader {
  const std::string& data;
  size_t at = 0;
  template <class T>
  bool get(T& v) {
    if (data.size() - at < sizeof(T)) return false;
    std::memcpy(&v, data.data() + at, sizeof(T));
    at += sizeof(T);
    return true;
  }
  template <class T>
  bool getArray(std::vector<T>& v, std::uint64_t n) {
    if (n > (data.size() - at) / sizeof(T)) return false;
    v.resize(n);
    std::memcpy(v.data(), data.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return true;
  }
};

std::uint64_t checksum(const std::string& payload) {
  StateHash h;
  h.addBytes(payload.data(), payload.size());
  return h.value();
}

bool decodeSnapshot(const std::string& payload, Snapshot& s, std::int64_t& step) {
  PayloadReader r{payload};
  std::uint64_t n = 0;
  return r.get(step) && r.get(s.time) && r.get(n) && r.getArray(s.id, n) &&
         r.getArray(s.position, n) && r.getArray(s.velocity, n) && r.getArray(s.omega, n) &&
         r.getArray(s.radius, n) && r.getArray(s.material, n) && r.at == payload.size();
}

[[noreturn]] void journalError(const std::string& path, const std::string& message) {
  GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), message);
}

// Parses "<prefix>_<digits>.vtp" into its step.
bool vtkStep(const std::string& name, std::int64_t& step) {
  for (const char* prefix : {"particles_", "walls_"}) {
    const size_t p = std::strlen(prefix);
    if (name.size() > p + 4 && name.compare(0, p, prefix) == 0 &&
        name.compare(name.size() - 4, 4, ".vtp") == 0) {
      const std::string digits = name.substr(p, name.size() - p - 4);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        return false;
      step = std::stoll(digits);
      return true;
    }
  }
  return false;
}

}  // namespace

class RunOutputs::Journal {
 public:
  // Starts a fresh journal, or (offset > 0) appends to the one there after cutting it at `offset`.
  Journal(std::string path, const std::string& fingerprint, std::uintmax_t offset = 0)
      : path_(std::move(path)) {
    if (offset > 0) {
      std::error_code ec;
      std::filesystem::resize_file(path_, offset, ec);
      if (ec) throw Error("cannot truncate " + path_ + ": " + ec.message(), GT_CODE_LOCATION);
    }
    file_ = std::fopen(path_.c_str(), offset > 0 ? "ab" : "wb");
    if (!file_)
      throw Error("cannot write " + path_ + ": " + std::strerror(errno), GT_CODE_LOCATION);
    if (offset == 0) {
      std::string header(kJournalMagic, sizeof kJournalMagic);
      put<std::uint64_t>(header, fingerprint.size());
      header += fingerprint;
      write(header);
    }
  }
  ~Journal() {
    if (file_) std::fclose(file_);
  }
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  void snapshot(const Snapshot& s, std::int64_t step) {
    std::string b;
    put(b, step);
    put(b, s.time);
    put<std::uint64_t>(b, s.id.size());
    putArray(b, s.id);
    putArray(b, s.position);
    putArray(b, s.velocity);
    putArray(b, s.omega);
    putArray(b, s.radius);
    putArray(b, s.material);
    record(kSnapshotRecord, b);
  }
  void mark(std::int64_t step, std::uint64_t snapshots) {
    std::string b;
    put(b, step);
    put(b, snapshots);
    record(kMarkRecord, b);
  }

 private:
  void record(std::uint32_t kind, const std::string& payload) {
    std::string b;
    put(b, kind);
    put<std::uint64_t>(b, payload.size());
    b += payload;
    put(b, checksum(payload));
    write(b);
  }
  void write(const std::string& bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() ||
        std::fflush(file_) != 0)
      throw Error("cannot write " + path_ + ": " + std::strerror(errno), GT_CODE_LOCATION);
  }
  std::string path_;
  std::FILE* file_ = nullptr;
};

void checkOutputDirectory(const std::string& directory, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path p(directory); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        GT_INPUT_ERROR((InputLocation{"", 0, 0, option}),
                       "'" + p.string() + "' exists and is not a directory (the output " +
                           (p == fs::path(directory) ? "folder" : "folder's parent") + ")");
      return;
    }
    if (p == p.parent_path()) return;
  }
}

RunOutputs::RunOutputs(std::string directory, const Simulation& sim, const ResultMetadata& metadata,
                       OutputOptions options)
    : directory_(std::move(directory)) {
  checkOutputDirectory(directory_, "output directory");
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw Error("cannot create " + directory_ + ": " + ec.message(), GT_CODE_LOCATION);
  result_ = std::make_unique<ResultWriter>(path("result.h5"), sim.def(), metadata);
  if (options.vtk) vtk_ = std::make_unique<VtkSeriesWriter>(path("vtk"));
}

RunOutputs::~RunOutputs() = default;

bool RunOutputs::snapshotDue(const Simulation& sim) const {
  const double interval = sim.def().snapshot_interval;
  return interval > 0 && sim.time() + 0.5 * sim.dt() >= next_snapshot_;
}

void RunOutputs::snapshot(const Simulation& sim) {
  GT_ASSERT(result_);
  if (sim.stepCount() == last_step_) return;
  const Snapshot s = sim.snapshot();
  result_->writeSnapshot(s, sim.stepCount());
  if (vtk_)
    vtk_->write(s, sim.stepCount(), sim.walls(), sim.meshes(), sim.def().domain_min,
                sim.def().domain_max);
  if (!fingerprint_.empty()) {
    if (!journal_) journal_ = std::make_unique<Journal>(path(kJournalFile), fingerprint_);
    journal_->snapshot(s, sim.stepCount());
  }
  counted(sim, sim.stepCount(), sim.time());
}

void RunOutputs::counted(const Simulation& sim, std::int64_t step, double time) {
  ++snapshots_;
  last_step_ = step;
  const double interval = sim.def().snapshot_interval;
  if (interval > 0)
    while (next_snapshot_ <= time + 0.5 * sim.dt()) next_snapshot_ += interval;
}

void RunOutputs::enableCheckpoints(std::string fingerprint) {
  GT_ASSERT(!fingerprint.empty() && snapshots_ == 0 && !journal_);
  fingerprint_ = std::move(fingerprint);
}

void RunOutputs::checkpoint(Simulation& sim) {
  GT_ASSERT(!fingerprint_.empty());
  if (!journal_) journal_ = std::make_unique<Journal>(path(kJournalFile), fingerprint_);
  journal_->mark(sim.stepCount(), snapshots_);  // first: the checkpoint must find its mark
  sim.saveCheckpoint(path(kCheckpointFile), fingerprint_);
}

std::int64_t RunOutputs::resume(Simulation& sim) {
  GT_ASSERT(!fingerprint_.empty() && result_ && snapshots_ == 0 && !journal_);
  const std::string checkpoint_path = path(kCheckpointFile), journal_path = path(kJournalFile);
  if (!std::filesystem::exists(checkpoint_path))
    journalError(checkpoint_path, "no checkpoint to resume from");
  std::ifstream in(journal_path, std::ios::binary);
  if (!in)
    journalError(journal_path, "cannot read the snapshot journal that goes with " +
                                   checkpoint_path + "; run without --resume to start afresh");
  char magic[sizeof kJournalMagic] = {};
  std::uint64_t length = 0;
  std::string stored;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&length), sizeof length);
  if (!in || std::memcmp(magic, kJournalMagic, sizeof magic) != 0 || length > (1u << 20))
    journalError(journal_path, "not a graintwin snapshot journal (damaged?)");
  stored.resize(length);
  in.read(stored.data(), static_cast<std::streamsize>(length));
  if (!in || stored != fingerprint_)
    journalError(checkpoint_path,
                 "the checkpoint was written for a different configuration (the config text or "
                 "the --set overrides changed); run without --resume to start afresh, or "
                 "restore the original configuration");
  sim.loadCheckpoint(checkpoint_path, fingerprint_);
  const std::int64_t step = sim.stepCount();

  // The snapshots before the checkpoint's mark, in order.
  std::uintmax_t end = 0;       // of the mark
  std::int64_t last_kept = -1;  // step of the last of them
  for (;;) {
    std::uint32_t kind = 0;
    std::uint64_t size = 0, sum = 0;
    in.read(reinterpret_cast<char*>(&kind), sizeof kind);
    in.read(reinterpret_cast<char*>(&size), sizeof size);
    if (!in || size > (std::uint64_t{1} << 40)) break;
    std::string payload(size, '\0');
    in.read(payload.data(), static_cast<std::streamsize>(size));
    in.read(reinterpret_cast<char*>(&sum), sizeof sum);
    if (!in || sum != checksum(payload)) break;
    if (kind == kSnapshotRecord) {
      Snapshot s;
      std::int64_t at = 0;
      if (!decodeSnapshot(payload, s, at)) break;
      result_->writeSnapshot(s, at);
      if (vtk_) vtk_->adopt(s.time, at);
      counted(sim, at, s.time);
      last_kept = at;
    } else if (kind == kMarkRecord) {
      PayloadReader r{payload};
      std::int64_t at = 0;
      std::uint64_t count = 0;
      if (!r.get(at) || !r.get(count)) break;
      if (at == step) {
        if (count != snapshots_)
          journalError(journal_path, "holds " + std::to_string(snapshots_) +
                                         " snapshots before the checkpoint's mark, which says " +
                                         std::to_string(count));
        end = static_cast<std::uintmax_t>(in.tellg());
        break;
      }
    } else {
      break;
    }
  }
  in.close();
  if (end == 0)
    journalError(journal_path, "has no mark for the checkpoint's step " + std::to_string(step) +
                                   " (damaged, or from another run); run without --resume to "
                                   "start afresh");
  if (vtk_) vtk_->writeCollections();
  journal_ = std::make_unique<Journal>(journal_path, fingerprint_, end);

  // What the interrupted run wrote after its checkpoint goes: VTK files of later steps (the
  // resumed run writes them again), that of its last state at the checkpoint's step unless it
  // was a snapshot due there, and result.h5 temporary files of a killed run.
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  const std::string own = "result.h5.tmp." + std::to_string(::getpid()) + ".";
  for (const auto& e : std::filesystem::directory_iterator(directory_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("result.h5.tmp.", 0) == 0 && name.rfind(own, 0) != 0) stale.push_back(e.path());
  }
  if (vtk_)
    for (const auto& e : std::filesystem::directory_iterator(vtk_->directory(), ec)) {
      std::int64_t at = 0;
      if (vtkStep(e.path().filename().string(), at) && at >= step && at != last_kept)
        stale.push_back(e.path());
    }
  for (const auto& p : stale) std::filesystem::remove(p, ec);
  resumed_from_step_ = step;
  return step;
}

void RunOutputs::removeCheckpoint() {
  journal_.reset();
  std::error_code ec;
  std::filesystem::remove(path(kCheckpointFile), ec);
  std::filesystem::remove(path(kJournalFile), ec);
}

void RunOutputs::finish(const Simulation& sim, RunSummary summary) {
  GT_ASSERT(result_);
  summary.snapshots = snapshots_;
  summary.resumed_from_step = resumed_from_step_;
  writeWallsCsv(path("walls.csv"), sim.wallForces());
  result_->writeWalls(sim.wallForces(), sim.def());
  result_->writeRun(summary);
  result_->close();
  result_.reset();
  writeSummary(path("summary.json"), summary);
}

void RunOutputs::abandon(RunSummary summary) {
  summary.snapshots = snapshots_;
  summary.resumed_from_step = resumed_from_step_;
  result_.reset();
  writeSummary(path("summary.json"), summary);
}

}  // namespace graintwin::sim
