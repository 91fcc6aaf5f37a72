#include "h5_util.h"

#include <algorithm>

#include "graintwin/core/error.h"

namespace graintwin::sim::h5 {

namespace {

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: cannot " + what, GT_CODE_LOCATION);
  return id;
}

void checkStatus(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: cannot " + what, GT_CODE_LOCATION);
}

Handle stringType(size_t size) {
  Handle type(check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  checkStatus(H5Tset_size(type, size), "size a string type");
  checkStatus(H5Tset_cset(type, H5T_CSET_UTF8), "set UTF-8");
  return type;
}

// Chunked, shuffled and deflated storage for `dims` (rank 1 or 2), rows chunked.
Handle chunkedCreation(const std::vector<hsize_t>& dims) {
  Handle dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "create dataset properties"), H5Pclose);
  if (dims[0] == 0) return dcpl;
  std::vector<hsize_t> chunk = dims;
  chunk[0] = std::min<hsize_t>(dims[0], 65536);
  checkStatus(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), "set chunks");
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
    checkStatus(H5Pset_shuffle(dcpl), "set shuffle");
    checkStatus(H5Pset_deflate(dcpl, 1), "set deflate");
  }
  return dcpl;
}

void writeArray(hid_t parent, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                const void* data, const std::string& unit) {
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                     "create a dataspace for " + name),
               H5Sclose);
  Handle dcpl = chunkedCreation(dims);
  Handle set(check(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                   "create dataset " + name),
             H5Dclose);
  if (dims[0] > 0)
    checkStatus(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset " + name);
  if (!unit.empty()) writeAttr(set, "unit", unit);
}

Handle scalarAttribute(hid_t object, const std::string& name, hid_t type) {
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  Handle space(check(H5Screate(H5S_SCALAR), "create a scalar dataspace"), H5Sclose);
  return Handle(check(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                      "create attribute " + name),
                H5Aclose);
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

herr_t Handle::reset() {
  herr_t status = 0;
  if (id_ >= 0 && close_) status = close_(id_);
  id_ = H5I_INVALID_HID;
  return status;
}

void silenceErrors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Handle createFile(const std::string& path) {
  silenceErrors();
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "create file access properties"), H5Pclose);
  checkStatus(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST), "set the format");
  return Handle(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "create " + path),
                H5Fclose);
}

Handle createGroup(hid_t parent, const std::string& name, const std::string& where) {
  Handle lcpl(check(H5Pcreate(H5P_LINK_CREATE), "create link properties"), H5Pclose);
  checkStatus(H5Pset_create_intermediate_group(lcpl, 1), "set intermediate groups");
  return Handle(check(H5Gcreate2(parent, name.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT),
                      "create group " + where),
                H5Gclose);
}

Handle openOrCreateGroup(hid_t parent, const std::string& name, const std::string& where) {
  if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0)
    return Handle(check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "open group " + where),
                  H5Gclose);
  return createGroup(parent, name, where);
}

ObservablesFile openObservables(const std::string& path) {
  silenceErrors();
  ObservablesFile f{Handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose), {}};
  if (f.file.get() < 0)
    throw Error("cannot open " + path + " to add the observables", GT_CODE_LOCATION);
  f.group = openOrCreateGroup(f.file, "observables", "/observables");
  return f;
}

void writeAttr(hid_t object, const std::string& name, const std::string& value) {
  Handle type = stringType(H5T_VARIABLE);  // variable length: h5py reads it as str
  Handle attr = scalarAttribute(object, name, type);
  const char* text = value.c_str();
  checkStatus(H5Awrite(attr, type, &text), "write attribute " + name);
}

void writeAttr(hid_t object, const std::string& name, double value) {
  Handle attr = scalarAttribute(object, name, H5T_NATIVE_DOUBLE);
  checkStatus(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
}

void writeAttr(hid_t object, const std::string& name, std::int64_t value) {
  Handle attr = scalarAttribute(object, name, H5T_NATIVE_INT64);
  checkStatus(H5Awrite(attr, H5T_NATIVE_INT64, &value), "write attribute " + name);
}

void writeDoubles(hid_t parent, const std::string& name, const std::vector<double>& values,
                  const std::string& unit) {
  writeArray(parent, name, H5T_NATIVE_DOUBLE, {values.size()}, values.data(), unit);
}

void writeVectors(hid_t parent, const std::string& name, const std::vector<Vec3>& values,
                  const std::string& unit) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  writeArray(parent, name, H5T_NATIVE_DOUBLE, {values.size(), 3}, values.data(), unit);
}

void writeInt64s(hid_t parent, const std::string& name, const std::vector<std::int64_t>& values,
                 const std::string& unit) {
  writeArray(parent, name, H5T_NATIVE_INT64, {values.size()}, values.data(), unit);
}

void writeInt32s(hid_t parent, const std::string& name, const std::vector<std::int32_t>& values,
                 const std::string& unit) {
  writeArray(parent, name, H5T_NATIVE_INT32, {values.size()}, values.data(), unit);
}

void writeScalar(hid_t parent, const std::string& name, double value, const std::string& unit) {
  Handle space(check(H5Screate(H5S_SCALAR), "create a scalar dataspace"), H5Sclose);
  Handle set(check(H5Dcreate2(parent, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                              H5P_DEFAULT, H5P_DEFAULT),
                   "create dataset " + name),
             H5Dclose);
  checkStatus(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value),
              "write dataset " + name);
  writeAttr(set, "unit", unit);
}

void writeStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values) {
  Handle type = stringType(H5T_VARIABLE);
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  const hsize_t n = values.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), "create a dataspace for " + name), H5Sclose);
  Handle set(
      check(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            "create dataset " + name),
      H5Dclose);
  if (n > 0)
    checkStatus(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()),
                "write dataset " + name);
}

}  // namespace graintwin::sim::h5
