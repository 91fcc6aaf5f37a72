#include "graintwin/sim/output/snapshot_journal.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>
#include <vector>

#include "graintwin/core/error.h"
#include "graintwin/core/state_hash.h"

namespace graintwin::sim {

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

// Reads the header and checks the fingerprint.
void readHeader(std::ifstream& in, const std::string& journal_path, const std::string& fingerprint,
                const std::string& checkpoint_path) {
  char magic[sizeof kJournalMagic] = {};
  std::uint64_t length = 0;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&length), sizeof length);
  if (!in || std::memcmp(magic, kJournalMagic, sizeof magic) != 0 || length > (1u << 20))
    journalError(journal_path, "not a graintwin snapshot journal (damaged?)");
  std::string stored(length, '\0');
  in.read(stored.data(), static_cast<std::streamsize>(length));
  if (!in || stored != fingerprint)
    journalError(checkpoint_path,
                 "the checkpoint was written for a different configuration (the config text or "
                 "the --set overrides changed); run without --resume to start afresh, or "
                 "restore the original configuration");
}

}  // namespace

SnapshotJournal::SnapshotJournal(std::string path, const std::string& fingerprint,
                                 std::uintmax_t offset)
    : path_(std::move(path)) {
  if (offset > 0) {
    std::error_code ec;
    std::filesystem::resize_file(path_, offset, ec);
    if (ec) throw Error("cannot truncate " + path_ + ": " + ec.message(), GT_CODE_LOCATION);
  }
  file_ = std::fopen(path_.c_str(), offset > 0 ? "ab" : "wb");
  if (!file_) throw Error("cannot write " + path_ + ": " + std::strerror(errno), GT_CODE_LOCATION);
  if (offset == 0) {
    std::string header(kJournalMagic, sizeof kJournalMagic);
    put<std::uint64_t>(header, fingerprint.size());
    header += fingerprint;
    write(header);
  }
}

SnapshotJournal::~SnapshotJournal() {
  if (file_) std::fclose(file_);
}

void SnapshotJournal::snapshot(const Snapshot& s, std::int64_t step) {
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

void SnapshotJournal::mark(std::int64_t step, std::uint64_t snapshots) {
  std::string b;
  put(b, step);
  put(b, snapshots);
  record(kMarkRecord, b);
}

void SnapshotJournal::record(std::uint32_t kind, const std::string& payload) {
  std::string b;
  put(b, kind);
  put<std::uint64_t>(b, payload.size());
  b += payload;
  put(b, checksum(payload));
  write(b);
}

void SnapshotJournal::write(const std::string& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() || std::fflush(file_) != 0)
    throw Error("cannot write " + path_ + ": " + std::strerror(errno), GT_CODE_LOCATION);
}

JournalReplay replayJournal(const std::string& journal_path, const std::string& fingerprint,
                            const std::string& checkpoint_path,
                            const std::function<std::int64_t()>& load_checkpoint,
                            const std::function<void(const Snapshot&, std::int64_t)>& take) {
  if (!std::filesystem::exists(checkpoint_path))
    journalError(checkpoint_path, "no checkpoint to resume from");
  std::ifstream in(journal_path, std::ios::binary);
  if (!in)
    journalError(journal_path, "cannot read the snapshot journal that goes with " +
                                   checkpoint_path + "; run without --resume to start afresh");
  readHeader(in, journal_path, fingerprint, checkpoint_path);
  JournalReplay out;
  out.step = load_checkpoint();
  std::uint64_t snapshots = 0;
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
      take(s, at);
      ++snapshots;
      out.last_kept = at;
    } else if (kind == kMarkRecord) {
      PayloadReader r{payload};
      std::int64_t at = 0;
      std::uint64_t count = 0;
      if (!r.get(at) || !r.get(count)) break;
      if (at == out.step) {
        if (count != snapshots)
          journalError(journal_path, "holds " + std::to_string(snapshots) +
                                         " snapshots before the checkpoint's mark, which says " +
                                         std::to_string(count));
        out.end = static_cast<std::uintmax_t>(in.tellg());
        break;
      }
    } else {
      break;
    }
  }
  if (out.end == 0)
    journalError(journal_path, "has no mark for the checkpoint's step " + std::to_string(out.step) +
                                   " (damaged, or from another run); run without --resume to "
                                   "start afresh");
  return out;
}

void removeAfterCheckpoint(const std::string& directory, const std::string& vtk_directory,
                           std::int64_t step, std::int64_t last_kept) {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  const std::string own = "result.h5.tmp." + std::to_string(::getpid()) + ".";
  for (const auto& e : std::filesystem::directory_iterator(directory, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("result.h5.tmp.", 0) == 0 && name.rfind(own, 0) != 0) stale.push_back(e.path());
  }
  if (!vtk_directory.empty())
    for (const auto& e : std::filesystem::directory_iterator(vtk_directory, ec)) {
      std::int64_t at = 0;
      if (vtkStep(e.path().filename().string(), at) && at >= step && at != last_kept)
        stale.push_back(e.path());
    }
  for (const auto& p : stale) std::filesystem::remove(p, ec);
}

}  // namespace graintwin::sim
