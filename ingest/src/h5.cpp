#include "h5.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <system_error>

#include "graintwin/core/error.h"

namespace graintwin::ingest::h5 {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error("HDF5: " + what, GT_CODE_LOCATION);
}

// A file's content is not what the record layout says: the user's input is damaged (or not a
// graintwin record), so an InputError naming the object; the caller adds the file name.
[[noreturn]] void failContent(const std::string& object, const std::string& what) {
  GT_INPUT_ERROR((InputLocation{"", 0, 0, object}),
                 what + " (damaged or not written by graintwin)");
}

// A read that fails on an object that exists: its type or shape does not convert.
void checkRead(herr_t status, const std::string& object, const std::string& expected) {
  if (status < 0) failContent(object, "cannot be read as " + expected);
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

void check(herr_t status, const char* op, const std::string& name) {
  if (status < 0) fail(std::string(op) + " failed for '" + name + "'");
}

Id stringType(H5T_cset_t cset = H5T_CSET_UTF8) {
  Id type(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, cset);
  return type;
}

// A variable-length memory string type with the character set of `object`'s stored type.
Id readStringType(hid_t stored) {
  const H5T_cset_t cset = H5Tget_cset(stored);
  return stringType(cset == H5T_CSET_ERROR ? H5T_CSET_UTF8 : cset);
}

Id chunkedProperties(hsize_t n, size_t element) {
  Id dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
  if (n == 0) return dcpl;
  const hsize_t chunk = std::clamp<hsize_t>(n, 1, (1u << 20) / element);
  H5Pset_chunk(dcpl, 1, &chunk);
  H5Pset_shuffle(dcpl);
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(dcpl, 4);
  return dcpl;
}

template <typename T>
void writeArray(hid_t parent, const std::string& name, std::span<const T> values, hid_t type,
                const std::string& unit) {
  const hsize_t n = values.size();
  Id space(check(H5Screate_simple(1, &n, nullptr), "dataspace"), H5Sclose);
  Id dcpl = chunkedProperties(n, sizeof(T));
  Id set(check(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
               "create dataset '" + name + "'"),
         H5Dclose);
  if (n > 0)
    check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write", name);
  if (!unit.empty()) writeAttr(set, "unit", unit);
}

// The most bytes a dataset that stores `stored` bytes may unpack to: deflate's ratio is at most
// 1032:1, so twice that, and small datasets (compact, or chunks not yet written, which read as
// fill values) up to 1 MiB. docs/record-schema.md states the bound.
constexpr hsize_t kCompressionAllowance = 2048;
constexpr hsize_t kSmallReadBytes = hsize_t{1} << 20;

}  // namespace

Id openDataset(hid_t parent, const std::string& name, const std::string& where) {
  if (!exists(parent, name))
    GT_INPUT_ERROR((InputLocation{"", 0, 0, where + "/" + name}),
                   "the record lacks this dataset (damaged or not written by graintwin)");
  const hid_t id = H5Dopen2(parent, name.c_str(), H5P_DEFAULT);
  if (id < 0) failContent(where + "/" + name, "expected a dataset");
  return Id(id, H5Dclose);
}

size_t readBytesBound(hid_t dataset, std::initializer_list<hsize_t> counts, size_t element,
                      const std::string& object) {
  hsize_t bytes = element;
  bool overflow = false;
  for (hsize_t n : counts) overflow = overflow || __builtin_mul_overflow(bytes, n, &bytes);
  // What the file holds for the dataset: its allocated storage, at most the file's size.
  hsize_t stored = H5Dget_storage_size(dataset);
  const hid_t file = H5Iget_file_id(dataset);
  hsize_t file_size = 0;
  if (file >= 0 && H5Fget_filesize(file, &file_size) >= 0) stored = std::min(stored, file_size);
  if (file >= 0) H5Fclose(file);
  hsize_t limit = 0;
  if (__builtin_mul_overflow(stored, kCompressionAllowance, &limit)) limit = ~hsize_t{0};
  limit = std::max(limit, kSmallReadBytes);
  limit = std::min<hsize_t>(limit, PTRDIFF_MAX);
  if (overflow || bytes > limit) {
    std::string claimed = "claims";
    for (hsize_t n : counts) claimed += (claimed.size() > 6 ? " x " : " ") + std::to_string(n);
    claimed += " elements of " + std::to_string(element) + " bytes";
    claimed +=
        overflow ? " (more bytes than 64 bits count)" : " (" + std::to_string(bytes) + " bytes)";
    failContent(object, "the dataset " + claimed + " but stores " + std::to_string(stored) +
                            " bytes; expected at most " + std::to_string(limit) +
                            " bytes unpacked (2048 times what is stored, or 1 MiB)");
  }
  return static_cast<size_t>(bytes);
}

namespace {

template <typename T>
std::vector<T> readArray(hid_t parent, const std::string& name, hid_t type,
                         const std::string& where) {
  Id set = openDataset(parent, name, where);
  Id space(H5Dget_space(set), H5Sclose);
  const std::string object = where + "/" + name;
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank != 1) failContent(object, "expected a 1-D dataset, found rank " + std::to_string(rank));
  Id stored(H5Dget_type(set), H5Tclose);
  const H5T_class_t kind = H5Tget_class(stored);
  if (kind != H5T_INTEGER && kind != H5T_FLOAT) failContent(object, "expected numbers");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  readBytesBound(set, {n}, sizeof(T), object);
  std::vector<T> out(n);
  if (n > 0)
    checkRead(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), object, "numbers");
  return out;
}

Id openAttr(hid_t object, const std::string& name, const std::string& where) {
  if (H5Aexists(object, name.c_str()) <= 0)
    GT_INPUT_ERROR((InputLocation{"", 0, 0, where}), "the record lacks the attribute '" + name +
                                                         "' (damaged or not written by graintwin)");
  const hid_t id = H5Aopen(object, name.c_str(), H5P_DEFAULT);
  if (id < 0) failContent(where, "attribute '" + name + "' cannot be opened");
  return Id(id, H5Aclose);
}

// A scalar attribute (or one element) of a class in `classes`; reading more into one value
// would overrun it. `expected` names the kind with its article ("a number").
Id openScalarAttr(hid_t object, const std::string& name, const std::string& where,
                  std::initializer_list<H5T_class_t> classes, const std::string& expected) {
  Id attr = openAttr(object, name, where);
  Id space(H5Aget_space(attr), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n != 1)
    failContent(where, "attribute '" + name + "': expected " + expected + ", found " +
                           std::to_string(n) + " elements");
  Id type(H5Aget_type(attr), H5Tclose);
  if (std::find(classes.begin(), classes.end(), H5Tget_class(type)) == classes.end())
    failContent(where, "attribute '" + name + "': expected " + expected + ", found another type");
  return attr;
}

}  // namespace

void silenceErrors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Id createFile(const std::string& path) {
  silenceErrors();
  Id fapl(check(H5Pcreate(H5P_FILE_ACCESS), "file access"), H5Pclose);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18);
  Id fcpl(check(H5Pcreate(H5P_FILE_CREATE), "file create"), H5Pclose);
  H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
  if (id < 0) throw Error("cannot create the HDF5 file " + path, GT_CODE_LOCATION);
  return Id(id, H5Fclose);
}

namespace {

// A file that is not there or cannot be read is named so, not taken for a non-HDF5 file.
void requireReadableFile(const std::string& path) {
  const InputLocation at{path, 0, 0, ""};
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) GT_INPUT_ERROR(at, "the file does not exist");
  if (error) GT_INPUT_ERROR(at, "cannot access the file: " + error.message());
  if (status.type() == fs::file_type::directory)
    GT_INPUT_ERROR(at, "this is a folder, not an HDF5 file");
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) GT_INPUT_ERROR(at, std::string("the file cannot be read: ") + std::strerror(errno));
  ::close(fd);
}

}  // namespace

Id openFile(const std::string& path) {
  silenceErrors();
  requireReadableFile(path);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "not an HDF5 file (or it cannot be read)");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "cannot open the HDF5 file");
  return Id(id, H5Fclose);
}

void closeFile(Id& file, const std::string& path) {
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) fail("flush failed for " + path);
  const hid_t id = file.release();
  if (H5Fclose(id) < 0) fail("close failed for " + path);
}

Id createGroup(hid_t parent, const std::string& name) {
  Id gcpl(check(H5Pcreate(H5P_GROUP_CREATE), "group properties"), H5Pclose);
  H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  return Id(check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT),
                  "create group '" + name + "'"),
            H5Gclose);
}

Id openGroup(hid_t parent, const std::string& name, const std::string& file) {
  if (!exists(parent, name) || !isGroup(parent, name))
    GT_INPUT_ERROR((InputLocation{file, 0, 0, name}), "the record has no group '" + name + "'");
  const hid_t id = H5Gopen2(parent, name.c_str(), H5P_DEFAULT);
  if (id < 0)
    GT_INPUT_ERROR(
        (InputLocation{file, 0, 0, name}),
        "the group '" + name + "' cannot be opened (damaged or not written by graintwin)");
  return Id(id, H5Gclose);
}

Id openChildGroup(hid_t parent, const std::string& name, const std::string& where) {
  const std::string object = where + "/" + name;
  if (!exists(parent, name) || !isGroup(parent, name)) failContent(object, "expected a group");
  const hid_t id = H5Gopen2(parent, name.c_str(), H5P_DEFAULT);
  if (id < 0) failContent(object, "the group cannot be opened");
  return Id(id, H5Gclose);
}

Id openAttrByIndex(hid_t object, hsize_t index, const std::string& where) {
  const hid_t id =
      H5Aopen_by_idx(object, ".", H5_INDEX_NAME, H5_ITER_INC, index, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) failContent(where, "attribute number " + std::to_string(index) + " cannot be opened");
  return Id(id, H5Aclose);
}

bool exists(hid_t parent, const std::string& path) {
  size_t at = 0;
  while (true) {
    const size_t slash = path.find('/', at);
    const std::string part = path.substr(0, slash);
    if (!part.empty() && H5Lexists(parent, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    at = slash + 1;
  }
}

bool isGroup(hid_t parent, const std::string& name) {
  H5O_info_t info;
  if (H5Oget_info_by_name(parent, name.c_str(), &info, H5P_DEFAULT) < 0) return false;
  return info.type == H5O_TYPE_GROUP;
}

std::vector<std::string> children(hid_t group) {
  std::vector<std::string> out;
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) return out;
  H5_index_t index = H5_INDEX_CRT_ORDER;
  Id gcpl(H5Gget_create_plist(group), H5Pclose);
  unsigned flags = 0;
  if (gcpl.get() < 0 || H5Pget_link_creation_order(gcpl, &flags) < 0 ||
      !(flags & H5P_CRT_ORDER_INDEXED))
    index = H5_INDEX_NAME;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size =
        H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (size < 0) continue;
    std::string name(static_cast<size_t>(size), '\0');
    H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, name.data(), name.size() + 1,
                       H5P_DEFAULT);
    out.push_back(name);
  }
  return out;
}

void writeAttr(hid_t object, const std::string& name, const std::string& value) {
  Id type = stringType();
  Id space(check(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  Id attr(check(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                "create attribute '" + name + "'"),
          H5Aclose);
  const char* text = value.c_str();
  check(H5Awrite(attr, type, &text), "write attribute", name);
}

void writeAttr(hid_t object, const std::string& name, double value) {
  Id space(check(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  Id attr(check(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT),
                "create attribute '" + name + "'"),
          H5Aclose);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "write attribute", name);
}

void writeAttr(hid_t object, const std::string& name, long long value) {
  Id space(check(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  Id attr(check(H5Acreate2(object, name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT),
                "create attribute '" + name + "'"),
          H5Aclose);
  check(H5Awrite(attr, H5T_NATIVE_LLONG, &value), "write attribute", name);
}

bool hasAttr(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

std::string readStringAttr(hid_t object, const std::string& name, const std::string& where) {
  Id attr = openScalarAttr(object, name, where, {H5T_STRING}, "a string");
  Id file_type(H5Aget_type(attr), H5Tclose);
  if (H5Tis_variable_str(file_type) > 0) {
    Id type = readStringType(file_type);
    char* text = nullptr;
    checkRead(H5Aread(attr, type, &text), where, "a string (attribute '" + name + "')");
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  const size_t size = H5Tget_size(file_type);
  std::string out(size, '\0');
  checkRead(H5Aread(attr, file_type, out.data()), where, "a string (attribute '" + name + "')");
  out.resize(std::strlen(out.c_str()));
  return out;
}

double readDoubleAttr(hid_t object, const std::string& name, const std::string& where) {
  Id attr = openScalarAttr(object, name, where, {H5T_FLOAT, H5T_INTEGER}, "a number");
  double v = 0;
  checkRead(H5Aread(attr, H5T_NATIVE_DOUBLE, &v), where, "a number (attribute '" + name + "')");
  return v;
}

long long readIntAttr(hid_t object, const std::string& name, const std::string& where) {
  Id attr = openScalarAttr(object, name, where, {H5T_INTEGER}, "an integer");
  long long v = 0;
  checkRead(H5Aread(attr, H5T_NATIVE_LLONG, &v), where, "an integer (attribute '" + name + "')");
  return v;
}

void writeDoubles(hid_t parent, const std::string& name, std::span<const double> values,
                  const std::string& unit) {
  writeArray<double>(parent, name, values, H5T_NATIVE_DOUBLE, unit);
}

void writeInt64s(hid_t parent, const std::string& name, std::span<const std::int64_t> values,
                 const std::string& unit) {
  writeArray<std::int64_t>(parent, name, values, H5T_NATIVE_INT64, unit);
}

void writeScalar(hid_t parent, const std::string& name, double value, const std::string& unit) {
  Id space(check(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  Id set(check(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               "create dataset '" + name + "'"),
         H5Dclose);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), "write", name);
  writeAttr(set, "unit", unit);
}

void writeString(hid_t parent, const std::string& name, const std::string& value) {
  Id type = stringType();
  Id space(check(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  Id set(check(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "create dataset '" + name + "'"),
         H5Dclose);
  const char* text = value.c_str();
  check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), "write", name);
}

void writeStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values) {
  Id type = stringType();
  const hsize_t n = values.size();
  Id space(check(H5Screate_simple(1, &n, nullptr), "dataspace"), H5Sclose);
  Id set(check(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "create dataset '" + name + "'"),
         H5Dclose);
  std::vector<const char*> texts;
  for (const auto& v : values) texts.push_back(v.c_str());
  if (n > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()), "write", name);
}

std::vector<double> readDoubles(hid_t parent, const std::string& name, const std::string& where) {
  return readArray<double>(parent, name, H5T_NATIVE_DOUBLE, where);
}

std::vector<std::int64_t> readInt64s(hid_t parent, const std::string& name,
                                     const std::string& where) {
  return readArray<std::int64_t>(parent, name, H5T_NATIVE_INT64, where);
}

double readScalar(hid_t parent, const std::string& name, const std::string& where) {
  Id set = openDataset(parent, name, where);
  Id space(H5Dget_space(set), H5Sclose);
  const std::string object = where + "/" + name;
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n != 1)
    failContent(object, "expected a scalar dataset, found " + std::to_string(n) + " elements");
  Id stored(H5Dget_type(set), H5Tclose);
  const H5T_class_t kind = H5Tget_class(stored);
  if (kind != H5T_INTEGER && kind != H5T_FLOAT) failContent(object, "expected a number");
  double v = 0;
  checkRead(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v), object, "a number");
  return v;
}

std::string readString(hid_t parent, const std::string& name, const std::string& where) {
  Id set = openDataset(parent, name, where);
  const std::string object = where + "/" + name;
  Id space(H5Dget_space(set), H5Sclose);
  Id stored(H5Dget_type(set), H5Tclose);
  if (H5Sget_simple_extent_npoints(space) != 1 || H5Tget_class(stored) != H5T_STRING ||
      H5Tis_variable_str(stored) <= 0)
    failContent(object, "expected one variable-length string");
  Id type = readStringType(stored);
  char* text = nullptr;
  checkRead(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), object, "a string");
  std::string out = text ? text : "";
  H5free_memory(text);
  return out;
}

std::vector<std::string> readStrings(hid_t parent, const std::string& name,
                                     const std::string& where) {
  Id set = openDataset(parent, name, where);
  Id space(H5Dget_space(set), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<std::string> out;
  if (n <= 0) return out;
  Id stored(H5Dget_type(set), H5Tclose);
  if (H5Tget_class(stored) != H5T_STRING || H5Tis_variable_str(stored) <= 0)
    failContent(where + "/" + name, "expected a list of variable-length strings");
  readBytesBound(set, {static_cast<hsize_t>(n)}, sizeof(char*), where + "/" + name);
  std::vector<char*> texts(static_cast<size_t>(n), nullptr);
  Id type = readStringType(stored);
  checkRead(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()), where + "/" + name,
            "strings");
  for (char* t : texts) {
    out.emplace_back(t ? t : "");
    H5free_memory(t);
  }
  return out;
}

std::vector<hsize_t> shape(hid_t parent, const std::string& name, const std::string& where) {
  Id set = openDataset(parent, name, where);
  Id space(H5Dget_space(set), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

ByteWriter::ByteWriter(hid_t parent, const std::string& name) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 1 << 20;
  Id space(check(H5Screate_simple(1, &zero, &unlimited), "dataspace"), H5Sclose);
  Id dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
  H5Pset_chunk(dcpl, 1, &chunk);
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(dcpl, 4);
  dataset_ = Id(
      check(H5Dcreate2(parent, name.c_str(), H5T_STD_U8LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
            "create dataset '" + name + "'"),
      H5Dclose);
}

void ByteWriter::append(const void* data, size_t size) {
  if (size == 0) return;
  const hsize_t offset = size_, count = size, total = size_ + size;
  check(H5Dset_extent(dataset_, &total), "extend", "bytes");
  Id file_space(H5Dget_space(dataset_), H5Sclose);
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &offset, nullptr, &count, nullptr);
  Id memory_space(check(H5Screate_simple(1, &count, nullptr), "dataspace"), H5Sclose);
  check(H5Dwrite(dataset_, H5T_NATIVE_UINT8, memory_space, file_space, H5P_DEFAULT, data), "write",
        "bytes");
  size_ = total;
}

std::string readBytes(hid_t parent, const std::string& name, const std::string& where) {
  Id set = openDataset(parent, name, where);
  Id space(H5Dget_space(set), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  readBytesBound(set, {static_cast<hsize_t>(std::max<hssize_t>(n, 0))}, 1, where + "/" + name);
  std::string out(static_cast<size_t>(std::max<hssize_t>(n, 0)), '\0');
  if (n > 0)
    checkRead(H5Dread(set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
              where + "/" + name, "bytes");
  return out;
}

}  // namespace graintwin::ingest::h5
