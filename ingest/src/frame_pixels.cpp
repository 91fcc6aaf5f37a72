#include "frame_pixels.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>

#include "graintwin/imageio/image_codec.h"

#include "graintwin/core/error.h"
#include "graintwin/ingest/frames.h"
#include "h5.h"

namespace graintwin::ingest {

namespace {

// The frame at `path`, decoded; InputError when it does not decode or has other than 8- or
// 16-bit pixels.
cv::Mat decodeFrame(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in),
                                         std::istreambuf_iterator<char>()};
  cv::Mat image;
  if (in.good() || in.eof()) image = imageio::decodeImage(bytes, imageio::Decode::unchanged);
  if (image.empty()) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "cannot decode the image");
  if (image.depth() != CV_8U && image.depth() != CV_16U)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "expected 8- or 16-bit pixels");
  return image;
}

// Frame i against the manifest's resolution (the first) or against the first frame.
void checkFrame(const cv::Mat& image, const cv::Mat& first, size_t i, const std::string& path,
                const std::vector<std::string>& files, int expected_width, int expected_height) {
  if (i == 0) {
    if (expected_width > 0 && (image.cols != expected_width || image.rows != expected_height))
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "camera.resolution_px"}),
                     "the frame is " + std::to_string(image.cols) + " x " +
                         std::to_string(image.rows) + " px but the manifest says " +
                         std::to_string(expected_width) + " x " + std::to_string(expected_height));
  } else if (image.type() != first.type() || image.rows != first.rows || image.cols != first.cols) {
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   "the frame differs in size or pixel type from the first frame " + files[0]);
  }
}

}  // namespace

void checkFrameImages(const std::string& directory, const std::vector<std::string>& files,
                      int expected_width, int expected_height) {
  cv::Mat first;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string path = (std::filesystem::path(directory) / files[i]).string();
    const cv::Mat image = decodeFrame(path);
    checkFrame(image, first, i, path, files, expected_width, expected_height);
    if (i == 0) first = image;
  }
}

std::vector<std::uint64_t> writeFramePixels(hid_t parent, const std::string& name,
                                            const std::string& directory,
                                            const std::vector<std::string>& files,
                                            int expected_width, int expected_height) {
  h5::Id dataset;
  hid_t type = H5T_STD_U8LE, memory_type = H5T_NATIVE_UINT8;
  hsize_t dims[4] = {0, 0, 0, 0};
  cv::Mat first;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string path = (std::filesystem::path(directory) / files[i]).string();
    const cv::Mat image = decodeFrame(path);
    checkFrame(image, first, i, path, files, expected_width, expected_height);
    if (i == 0) {
      first = image;
      if (image.depth() == CV_16U) {
        type = H5T_STD_U16LE;
        memory_type = H5T_NATIVE_UINT16;
      }
      dims[1] = static_cast<hsize_t>(image.rows);
      dims[2] = static_cast<hsize_t>(image.cols);
      dims[3] = static_cast<hsize_t>(image.channels());
      const hsize_t start[4] = {0, dims[1], dims[2], dims[3]};
      const hsize_t max[4] = {H5S_UNLIMITED, dims[1], dims[2], dims[3]};
      const hsize_t chunk[4] = {1, dims[1], dims[2], dims[3]};
      h5::Id space(H5Screate_simple(4, start, max), H5Sclose);
      h5::Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
      H5Pset_chunk(dcpl, 4, chunk);
      if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(dcpl, 4);
      dataset = h5::Id(
          H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
      if (dataset.get() < 0) throw Error("HDF5: cannot create " + name, GT_CODE_LOCATION);
    }
    const cv::Mat pixels = image.isContinuous() ? image : image.clone();
    dims[0] = i + 1;
    if (H5Dset_extent(dataset, dims) < 0)
      throw Error("HDF5: cannot extend " + name, GT_CODE_LOCATION);
    h5::Id file_space(H5Dget_space(dataset), H5Sclose);
    const hsize_t offset[4] = {i, 0, 0, 0};
    const hsize_t count[4] = {1, dims[1], dims[2], dims[3]};
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, offset, nullptr, count, nullptr);
    h5::Id memory_space(H5Screate_simple(4, count, nullptr), H5Sclose);
    if (H5Dwrite(dataset, memory_type, memory_space, file_space, H5P_DEFAULT, pixels.data) < 0)
      throw Error("HDF5: cannot write frame " + std::to_string(i), GT_CODE_LOCATION);
  }
  if (dataset.get() >= 0) {
    h5::writeAttr(dataset, "layout",
                  std::string("frame, row, column, channel (OpenCV order: BGR)"));
    h5::writeAttr(dataset, "unit", std::string("-"));
  }
  return {dims[0], dims[1], dims[2], dims[3]};
}

void checkFramePixelsDataset(hid_t parent, const std::string& name, size_t frames,
                             int expected_width, int expected_height) {
  const std::string object = "/frames/" + name;
  const std::vector<hsize_t> dims = h5::shape(parent, name, "/frames");
  const InputLocation at{"", 0, 0, object};  // the caller adds the file
  if (dims.size() != 4)
    GT_INPUT_ERROR(at, "expected a 4-D dataset [frames, height, width, channels] (damaged record)");
  if (dims[0] != frames)
    GT_INPUT_ERROR(at, "the record holds " + std::to_string(dims[0]) + " frames of pixels but " +
                           std::to_string(frames) + " frame files in /frames/files");
  if (expected_width > 0 &&
      (dims[2] != hsize_t(expected_width) || dims[1] != hsize_t(expected_height)))
    GT_INPUT_ERROR((InputLocation{"", 0, 0, object + " (camera.resolution_px)"}),
                   "the frames are " + std::to_string(dims[2]) + " x " + std::to_string(dims[1]) +
                       " px but the manifest says " + std::to_string(expected_width) + " x " +
                       std::to_string(expected_height));
  for (size_t i = 0; i < frames; ++i) readFramePixels(parent, name, i);
}

std::vector<std::uint8_t> readFramePixels(hid_t parent, const std::string& name, size_t index) {
  h5::Id dataset(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
  const InputLocation at{"", 0, 0, "/frames/" + name};  // the caller adds the file
  if (dataset.get() < 0) GT_INPUT_ERROR(at, "expected a dataset (damaged record)");
  h5::Id file_space(H5Dget_space(dataset), H5Sclose);
  hsize_t dims[4];
  if (H5Sget_simple_extent_ndims(file_space) != 4)
    GT_INPUT_ERROR(at, "expected a 4-D dataset [frames, height, width, channels] (damaged record)");
  H5Sget_simple_extent_dims(file_space, dims, nullptr);
  if (index >= dims[0])
    GT_INPUT_ERROR(at, "frame " + std::to_string(index) + " is out of range: the record has " +
                           std::to_string(dims[0]) + " frames");
  h5::Id type(H5Dget_type(dataset), H5Tclose);
  const size_t element = H5Tget_size(type);
  if (H5Tget_class(type) != H5T_INTEGER || (element != 1 && element != 2))
    GT_INPUT_ERROR(at, "expected 8- or 16-bit unsigned pixels (damaged record)");
  // One frame's bytes, overflow-checked and bounded by what the dataset stores.
  const size_t bytes =
      h5::readBytesBound(dataset, {dims[1], dims[2], dims[3]}, element, "/frames/" + name);
  const hsize_t offset[4] = {index, 0, 0, 0};
  const hsize_t count[4] = {1, dims[1], dims[2], dims[3]};
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, offset, nullptr, count, nullptr);
  h5::Id memory_space(H5Screate_simple(4, count, nullptr), H5Sclose);
  std::vector<std::uint8_t> out(bytes);
  const hid_t memory_type = element == 2 ? H5T_NATIVE_UINT16 : H5T_NATIVE_UINT8;
  if (H5Dread(dataset, memory_type, memory_space, file_space, H5P_DEFAULT, out.data()) < 0)
    GT_INPUT_ERROR(at, "cannot read frame " + std::to_string(index) + " (damaged record)");
  return out;
}

}  // namespace graintwin::ingest
