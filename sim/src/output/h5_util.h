// A thin RAII layer over the HDF5 C API, private to sim's outputs. Every failure becomes a
// graintwin::Error naming the HDF5 path.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/core/vec3.h"

namespace graintwin::sim::h5 {

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  // Closes now; returns the close call's status (negative on failure).
  herr_t reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

void silenceErrors();  // HDF5 prints nothing; failures come back as exceptions

// A new file (truncating), in the 1.8+ format so that attributes may exceed 64 kB.
Handle createFile(const std::string& path);
Handle createGroup(hid_t parent, const std::string& name, const std::string& where);
// The group `name` under `parent`, opened when it exists, created (as createGroup) otherwise.
Handle openOrCreateGroup(hid_t parent, const std::string& name, const std::string& where);
// An existing, closed file opened for writing, its /observables group opened or created: where
// the rig reports add their observables to a result.h5 (Error naming the file otherwise).
struct ObservablesFile {
  Handle file, group;
};
ObservablesFile openObservables(const std::string& path);

void writeAttr(hid_t object, const std::string& name, const std::string& value);
void writeAttr(hid_t object, const std::string& name, double value);
void writeAttr(hid_t object, const std::string& name, std::int64_t value);

// Datasets with a "unit" attribute; N-element or N x 3 (Vec3 rows); chunked and deflated.
void writeDoubles(hid_t parent, const std::string& name, const std::vector<double>& values,
                  const std::string& unit);
void writeVectors(hid_t parent, const std::string& name, const std::vector<Vec3>& values,
                  const std::string& unit);
void writeInt64s(hid_t parent, const std::string& name, const std::vector<std::int64_t>& values,
                 const std::string& unit);
void writeInt32s(hid_t parent, const std::string& name, const std::vector<std::int32_t>& values,
                 const std::string& unit);
void writeScalar(hid_t parent, const std::string& name, double value, const std::string& unit);
void writeStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values);

}  // namespace graintwin::sim::h5
