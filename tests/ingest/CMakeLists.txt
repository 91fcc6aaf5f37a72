find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
graintwin_add_test(test_ingest
  SOURCES test_sha256.cpp test_csv.cpp test_manifest.cpp test_record.cpp test_frames.cpp
  LIBS graintwin::ingest opencv_core opencv_imgcodecs ${HDF5_C_LIBRARIES})
target_include_directories(test_ingest PRIVATE ${HDF5_C_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
