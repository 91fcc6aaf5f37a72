# One test executable per module, linking only that module, so a stray dependency shows.
# Each registers its Catch2 cases with CTest.
add_library(graintwin_test_main STATIC test_main.cpp)
target_link_libraries(graintwin_test_main PUBLIC Catch2::Catch2)

function(graintwin_add_test name)
  # SERIAL: the cases run alone (tests that time signals to child processes).
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE graintwin_test_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE GRAINTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # A short OpenMP spin (app/openmp_wait_policy.h): ctest -j runs several multi-threaded cases
  # on the same cores, where libgomp's default spinning makes them many times slower.
  set(env ENVIRONMENT "GOMP_SPINCOUNT=1000")
  if(ARG_SERIAL)
    catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES RUN_SERIAL TRUE ${env})
  else()
    catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES ${env})
  endif()
endfunction()

foreach(module core sim vision ingest compare twin calibrate diagnose app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
