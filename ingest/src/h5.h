// A thin RAII layer over the HDF5 C API (private to ingest). A failure to write becomes a
// graintwin::Error naming the HDF5 path. Reading a file that is not HDF5, or an object that is
// missing or of the wrong type or shape, is an InputError naming the object (key) but not the
// file: the callers that know the file add it.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace graintwin::ingest::h5 {

class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Id() { reset(); }
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Id& operator=(Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  hid_t release() {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

void silenceErrors();  // HDF5 prints nothing; errors come back as exceptions

Id createFile(const std::string& path);
Id openFile(const std::string& path);  // read-only; InputError when not HDF5 or unreadable
void closeFile(Id& file, const std::string& path);  // flushes; throws on failure

Id createGroup(hid_t parent, const std::string& name);
Id openGroup(hid_t parent, const std::string& name, const std::string& file);
// The group or dataset `name` below `parent`, whose path in the file is `where`; InputError
// naming where/name when it is missing, of another kind, or cannot be opened.
Id openChildGroup(hid_t parent, const std::string& name, const std::string& where);
Id openDataset(hid_t parent, const std::string& name, const std::string& where);
// The attribute at `index` (by name) of `object` (at `where`); InputError naming where.
Id openAttrByIndex(hid_t object, hsize_t index, const std::string& where);
// Bytes that reading counts[0] x counts[1] x ... elements of `element` bytes from `dataset`
// allocates (overflow-checked); InputError naming `object` when the dataset cannot hold them: more
// than 2048 times its storage (at most the file's size) and more than 1 MiB. Call before
// allocating a buffer from a dataspace: a damaged extent would be bad_alloc or length_error.
size_t readBytesBound(hid_t dataset, std::initializer_list<hsize_t> counts, size_t element,
                      const std::string& object);
bool exists(hid_t parent, const std::string& path);  // every link along the path
std::vector<std::string> children(hid_t group);      // names, in creation/name order
bool isGroup(hid_t parent, const std::string& name);

void writeAttr(hid_t object, const std::string& name, const std::string& value);
void writeAttr(hid_t object, const std::string& name, double value);
void writeAttr(hid_t object, const std::string& name, long long value);
bool hasAttr(hid_t object, const std::string& name);
std::string readStringAttr(hid_t object, const std::string& name, const std::string& where);
double readDoubleAttr(hid_t object, const std::string& name, const std::string& where);
long long readIntAttr(hid_t object, const std::string& name, const std::string& where);

// 1-D chunked, shuffled and deflated datasets.
void writeDoubles(hid_t parent, const std::string& name, std::span<const double> values,
                  const std::string& unit);
void writeInt64s(hid_t parent, const std::string& name, std::span<const std::int64_t> values,
                 const std::string& unit);
void writeScalar(hid_t parent, const std::string& name, double value, const std::string& unit);
void writeString(hid_t parent, const std::string& name, const std::string& value);
void writeStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values);

std::vector<double> readDoubles(hid_t parent, const std::string& name, const std::string& where);
std::vector<std::int64_t> readInt64s(hid_t parent, const std::string& name,
                                     const std::string& where);
double readScalar(hid_t parent, const std::string& name, const std::string& where);
std::string readString(hid_t parent, const std::string& name, const std::string& where);
std::vector<std::string> readStrings(hid_t parent, const std::string& name,
                                     const std::string& where);
// Rank and dimensions of a dataset.
std::vector<hsize_t> shape(hid_t parent, const std::string& name, const std::string& where);

// An extendible 1-D uint8 dataset filled block by block (for embedded files).
class ByteWriter {
 public:
  ByteWriter(hid_t parent, const std::string& name);
  void append(const void* data, size_t size);
  hid_t dataset() const { return dataset_; }

 private:
  Id dataset_;
  hsize_t size_ = 0;
};
std::string readBytes(hid_t parent, const std::string& name, const std::string& where);

}  // namespace graintwin::ingest::h5
