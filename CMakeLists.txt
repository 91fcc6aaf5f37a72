cmake_minimum_required(VERSION 3.25)
project(graintwin VERSION 0.1.0 LANGUAGES C CXX)

# Release with -O3 unless the user asks otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GRAINTWIN_BUILD_TESTS "Build the Catch2 test executables" ON)
option(GRAINTWIN_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(cmake/InstructionSet.cmake)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_compile_definitions(GRAINTWIN_VERSION="${PROJECT_VERSION}")

add_subdirectory(core)
# Modules in dependency order: core <- imageio <- sim, vision, ingest <- compare <- twin <-
# calibrate <- diagnose <- app (imageio: image and video files, OpenCV's codecs loaded on first
# use).
foreach(module imageio sim vision ingest compare twin calibrate diagnose)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(TARGET graintwin_sim)
  add_subdirectory(bench)
  add_subdirectory(app)
  add_subdirectory(tools)  # data-set generators (make_drum_mesh)
endif()

if(GRAINTWIN_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
