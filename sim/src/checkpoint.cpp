#include "graintwin/sim/checkpoint.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <type_traits>

#include "body_arrays.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/core/state_hash.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

constexpr char kMagic[8] = {'G', 'T', 'C', 'H', 'K', 'P', 'T', '\0'};

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod<std::uint64_t>(v.size());
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    buf_.append(s);
  }
  std::string& buffer() { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  Reader(std::string data, std::string path) : data_(std::move(data)), path_(std::move(path)) {}
  template <class T>
  void pod(T& v) {
    need(sizeof(T));
    std::memcpy(&v, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n > (data_.size() - at_) / std::max<size_t>(sizeof(T), 1)) fail("array length " + std::to_string(n) + " runs past the end");
    v.resize(n);
    std::memcpy(v.data(), data_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  void str(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    need(n);
    s.assign(data_, at_, n);
    at_ += n;
  }
  [[noreturn]] void fail(const std::string& what) const {
    GT_INPUT_ERROR((InputLocation{path_, 0, 0, "byte " + std::to_string(at_)}),
                   "corrupt checkpoint: " + what);
  }
  size_t position() const { return at_; }
  size_t size() const { return data_.size(); }

 private:
  void need(size_t n) const {
    if (at_ + n > data_.size()) fail("truncated (needs " + std::to_string(n) + " more bytes)");
  }
  std::string data_;
  std::string path_;
  size_t at_ = 0;
};

// One function lists the state for both directions, so saving and loading cannot drift apart.
template <class IO>
void transferParticles(IO& io, ParticleArrays& p) {
  io.vec(p.position); io.vec(p.velocity); io.vec(p.omega); io.vec(p.velocity_half);
  io.vec(p.omega_half); io.vec(p.force); io.vec(p.torque); io.vec(p.spin_resistance);
  io.vec(p.radius); io.vec(p.inv_mass); io.vec(p.inv_inertia); io.vec(p.material); io.vec(p.body);
  io.vec(p.body_offset); io.vec(p.mass); io.vec(p.inv_rolling_inertia); io.vec(p.id);
  io.vec(p.reference_position);
}

template <class IO>
void transferBodies(IO& io, ClumpBodies& b) {
  forEachBodyArray(io, b);
  io.vec(b.member_offsets); io.vec(b.members);
}

// Walks a transfer list and finds whether all its arrays have one length, so that the check
// of a loaded state can never miss an array the list gained.
class LengthCheck {
 public:
  template <class T>
  void vec(const std::vector<T>& v) {
    if (!seen_) length_ = v.size();
    same_ = same_ && v.size() == length_;
    seen_ = true;
  }
  bool all(size_t length) const { return same_ && (!seen_ || length_ == length); }

 private:
  size_t length_ = 0;
  bool seen_ = false, same_ = true;
};

template <class IO>
void transferNeighbors(IO& io, NeighborList& n, std::uint32_t version) {
  io.vec(n.offsets); io.vec(n.neighbor); io.vec(n.shear); io.vec(n.rolling);
  io.vec(n.reaction_force); io.vec(n.reaction_torque); io.vec(n.reaction_spin_resistance);
  io.vec(n.bridge); io.vec(n.reverse_offsets); io.vec(n.reverse_slots); io.vec(n.wall_offsets);
  io.vec(n.wall_index); io.vec(n.wall_shear); io.vec(n.wall_rolling); io.vec(n.wall_force);
  io.vec(n.wall_torque); io.vec(n.wall_bridge); io.pod(n.builds);
  io.vec(n.mesh_row_offsets); io.vec(n.mesh_row_mesh); io.vec(n.mesh_cand_offsets);
  io.vec(n.mesh_candidates); io.vec(n.mesh_shear); io.vec(n.mesh_rolling); io.vec(n.mesh_normal);
  io.vec(n.mesh_active); io.vec(n.mesh_force); io.vec(n.mesh_torque);
  if (version >= 7) io.vec(n.mesh_bridge);
}

// What makes a loaded state unusable (arrays of different lengths, indices out of range), or
// empty. A file of the right version and checksum but another layout (a development build)
// reads as such a state; stepping it would run off the arrays.
std::string inconsistency(ParticleArrays& p, ClumpBodies& b, const NeighborList& nl, size_t walls) {
  const size_t n = p.size(), nb = b.size();
  LengthCheck particles, bodies;
  transferParticles(particles, p);
  if (!particles.all(n)) return "particle arrays of different lengths";
  forEachBodyArray(bodies, b);
  if (!bodies.all(nb)) return "clump body arrays of different lengths";
  for (std::int32_t k : p.body)
    if (k >= static_cast<std::int64_t>(nb))
      return "a particle names a clump body that is not there";
  if (nb > 0) {
    if (b.member_offsets.size() != nb + 1 ||
        b.member_offsets.back() != static_cast<std::int64_t>(b.members.size()))
      return "clump member rows do not match the members";
  } else if (!b.members.empty() || b.member_offsets.size() > 1) {
    return "clump member rows without clump bodies";
  }
  for (std::int32_t m : b.members)
    if (m < 0 || static_cast<size_t>(m) >= n) return "a clump member index is out of range";
  auto rows_ok = [n](const std::vector<std::int32_t>& offsets, size_t entries) {
    if (offsets.empty()) return entries == 0;
    if (offsets.size() != n + 1 || offsets.front() != 0 ||
        static_cast<size_t>(offsets.back()) != entries)
      return false;
    for (size_t i = 0; i < n; ++i)
      if (offsets[i] > offsets[i + 1]) return false;
    return true;
  };
  const size_t slots = nl.neighbor.size(), wslots = nl.wall_index.size();
  if (!rows_ok(nl.offsets, slots) || !rows_ok(nl.reverse_offsets, nl.reverse_slots.size()) ||
      nl.reverse_slots.size() != slots || !rows_ok(nl.wall_offsets, wslots))
    return "neighbour list rows do not match their entries";
  for (std::int32_t j : nl.neighbor)
    if (j < 0 || static_cast<size_t>(j) >= n) return "a neighbour index is out of range";
  for (std::int32_t s : nl.reverse_slots)
    if (s < 0 || static_cast<size_t>(s) >= slots) return "a reverse neighbour slot is out of range";
  const bool per_slot_ok =
      nl.shear.size() == slots && nl.reaction_force.size() == slots &&
      nl.reaction_torque.size() == slots && (nl.rolling.empty() || nl.rolling.size() == slots) &&
      (nl.reaction_spin_resistance.empty() || nl.reaction_spin_resistance.size() == slots) &&
      (nl.bridge.empty() || nl.bridge.size() == slots);
  if (!per_slot_ok) return "neighbour slot arrays of different lengths";
  for (std::int32_t w : nl.wall_index)
    if (w < 0 || static_cast<size_t>(w) >= walls) return "a wall index is out of range";
  if (nl.wall_shear.size() != wslots || nl.wall_force.size() != wslots ||
      nl.wall_torque.size() != wslots)
    return "wall slot arrays of different lengths";
  if (!nl.mesh_row_offsets.empty() && nl.mesh_row_offsets.size() != n + 1)
    return "mesh rows do not match the particles";
  if (!nl.mesh_bridge.empty() && nl.mesh_bridge.size() != nl.mesh_active.size())
    return "mesh bridge slots do not match the mesh rows";
  return {};
}

}  // namespace

// `version`: the format being read (older ones lack the state added since) or written.
template <class IO>
void Simulation::transferState(IO& io, std::uint32_t version) {
  io.pod(time_); io.pod(step_); io.pod(next_wall_record_); io.pod(wall_accum_steps_);
  io.pod(skin_); io.pod(max_displacement_); io.pod(wall_displacement_);
  io.pod(last_kinetic_energy_); io.pod(interaction_range_); io.pod(next_particle_id_);
  transferParticles(io, particles_);
  transferBodies(io, bodies_);
  transferNeighbors(io, neighbors_, version);
  for (auto& w : walls_) {
    io.pod(w.def.point); io.pod(w.def.normal); io.pod(w.translation); io.pod(w.velocity);
    io.pod(w.angular_velocity); io.pod(w.pivot);
    io.vec(w.def.motion);  // may have been replaced by setWallMotion
    if (version >= 7) io.pod(w.removed);
  }
  for (auto& m : meshes_) {
    io.pod(m.translation); io.pod(m.orientation); io.pod(m.velocity); io.pod(m.angular_velocity);
    io.pod(m.pivot); io.pod(m.moved);
    io.vec(m.def.motion);
    if (version >= 7) io.pod(m.removed);
  }
  if (version >= 7) io.vec(deletions_);
  for (auto& h : wall_history_) {
    io.vec(h.time); io.vec(h.force); io.vec(h.torque);
  }
  io.vec(wall_force_accum_); io.vec(wall_torque_accum_);
  io.vec(pour_states_);
  for (auto& pending : pour_pending_) io.vec(pending);
  for (auto& r : pour_random_) {
    std::string state = r.save();
    io.str(state);
    r.restore(state);
  }
}

void Simulation::saveCheckpoint(const std::string& path, const std::string& fingerprint,
                                const std::string& run_state) {
  if (listsStale()) particlesChanged();  // as step() does: a file whose lists match its particles
  Writer w;
  w.buffer().append(kMagic, sizeof kMagic);
  w.pod(kCheckpointVersion);
  w.str(fingerprint);
  w.pod<std::uint64_t>(walls_.size());
  w.pod<std::uint64_t>(def_.pours.size());
  w.pod<std::uint64_t>(meshes_.size());
  transferState(w, kCheckpointVersion);
  w.str(run_state);
  StateHash h;
  h.addBytes(w.buffer().data(), w.buffer().size());
  w.pod(h.value());
  writeFileAtomically(path, w.buffer());
}

void Simulation::loadCheckpoint(const std::string& path, const std::string& fingerprint,
                                std::string* run_state) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "is a directory, not a checkpoint file");
  std::ifstream in(path, std::ios::binary);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "cannot read the checkpoint");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() < sizeof kMagic + 12 || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "not a graintwin checkpoint");
  std::uint64_t stored = 0;
  std::memcpy(&stored, data.data() + data.size() - sizeof stored, sizeof stored);
  StateHash h;
  h.addBytes(data.data(), data.size() - sizeof stored);
  if (h.value() != stored)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "corrupt checkpoint: checksum mismatch (truncated or damaged)");
  Reader r(data.substr(sizeof kMagic, data.size() - sizeof kMagic - sizeof stored), path);
  std::uint32_t version = 0;
  r.pod(version);
  if (version != kCheckpointVersion && version != kOldestReadableCheckpointVersion)
    GT_INPUT_ERROR(
        (InputLocation{path, 0, 0, ""}),
        "checkpoint format version " + std::to_string(version) +
            (version < kCheckpointVersion ? " (an older graintwin)" : " (a newer graintwin)") +
            ", this graintwin reads " + std::to_string(kCheckpointVersion) + " (and " +
            std::to_string(kOldestReadableCheckpointVersion) +
            ") only; run without --resume to start afresh");
  std::string stored_fingerprint;
  r.str(stored_fingerprint);
  if (stored_fingerprint != fingerprint)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   "the checkpoint was written for another configuration; start afresh or restore the original config");
  std::uint64_t walls = 0, pours = 0, meshes = 0;
  r.pod(walls);
  r.pod(pours);
  r.pod(meshes);
  if (walls != walls_.size() || pours != def_.pours.size() || meshes != meshes_.size())
    r.fail("wall, mesh or pour count differs from the configuration");
  // Read into a copy and take it only once it has been read whole and found consistent: a file
  // that fails half-way leaves this simulation as it was, never half loaded.
  Simulation staged = *this;
  staged.transferState(r, version);
  // Version 6 kept no bridges on meshes: those in contact then hold one.
  if (version < 7 && staged.layout_.bridges && staged.neighbors_.mesh_bridge.empty())
    staged.neighbors_.mesh_bridge = staged.neighbors_.mesh_active;
  std::string stored_run_state;
  r.str(stored_run_state);
  if (r.position() != r.size()) r.fail("unread bytes after the state");
  const std::string problem =
      inconsistency(staged.particles_, staged.bodies_, staged.neighbors_, walls_.size());
  if (!problem.empty()) r.fail(problem);
  staged.copyMemberRows();  // derived from the particles, not saved
  *this = std::move(staged);
  if (run_state) *run_state = std::move(stored_run_state);
  split_.clear();  // the learnt costs were of the particles before: estimated afresh
}

}  // namespace graintwin::sim
