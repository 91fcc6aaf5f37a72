# graintwin::ingest: lab recordings (manifest, load-cell CSV, frames) into one HDF5 record.
# Depends on core and imageio (frames) only, plus libcsv and HDF5's C API.
find_library(GRAINTWIN_LIBCSV csv REQUIRED)
find_path(GRAINTWIN_LIBCSV_INCLUDE csv.h REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)

add_library(graintwin_ingest
  src/reading_unit.cpp
  src/iso8601.cpp
  src/repair.cpp
  src/number_text.cpp
  src/csv_dialect.cpp
  src/load_cell_csv.cpp
  src/manifest.cpp
  src/load_cell_signal.cpp
  src/frames.cpp
  src/frame_pixels.cpp
  src/h5.cpp
  src/record.cpp
  src/experiment.cpp
)
add_library(graintwin::ingest ALIAS graintwin_ingest)
target_include_directories(graintwin_ingest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${GRAINTWIN_LIBCSV_INCLUDE} ${HDF5_C_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(graintwin_ingest PUBLIC graintwin::core
  PRIVATE graintwin::imageio ${GRAINTWIN_LIBCSV} ${HDF5_C_LIBRARIES} opencv_core)

# The CSV throughput benchmark (a figure, not a test): built here so that it does not wait for
# the bench/ library, which needs the simulator.
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/ingest_bench.cpp)
  add_executable(bench_csv ${PROJECT_SOURCE_DIR}/bench/bench_csv_main.cpp
                           ${PROJECT_SOURCE_DIR}/bench/ingest_bench.cpp)
  target_include_directories(bench_csv PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_link_libraries(bench_csv PRIVATE graintwin::ingest)
endif()

# libFuzzer targets (clang; scripts/fuzz-ingest.sh builds them with sanitizer flags for the
# whole tree and runs each for a bounded time).
if(GRAINTWIN_FUZZ)
  foreach(target csv manifest)
    add_executable(fuzz_ingest_${target} fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_ingest_${target} PRIVATE graintwin::ingest)
    target_compile_options(fuzz_ingest_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_ingest_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
