# The instruction set the code is compiled for (GRAINTWIN_CPU):
#   baseline  the compiler's default (any x86-64): portable binaries. The default.
#   auto      x86-64-v3 (AVX2 and FMA: Intel Core since 2013, AMD since 2015) when the compiler and
#             the building machine have it, else baseline. The DEM kernels run 10-15 % faster
#             (bench settle10k, clumps10k); results differ from a baseline build in the last bits
#             (fused multiply-adds), which changes the realisation of chaotic runs.
#   native    -march=native: everything this CPU has; binaries stop being portable.
set(GRAINTWIN_CPU "baseline" CACHE STRING "Instruction set: baseline, auto or native")
set_property(CACHE GRAINTWIN_CPU PROPERTY STRINGS baseline auto native)

if(GRAINTWIN_CPU STREQUAL "native")
  add_compile_options(-march=native)
elseif(GRAINTWIN_CPU STREQUAL "auto")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=x86-64-v3 GRAINTWIN_COMPILER_HAS_X86_64_V3)
  if(GRAINTWIN_COMPILER_HAS_X86_64_V3)
    try_run(GRAINTWIN_X86_64_V3_RUN GRAINTWIN_X86_64_V3_BUILT ${CMAKE_BINARY_DIR}/cpu_probe
            SOURCES ${CMAKE_CURRENT_LIST_DIR}/cpu_supports_x86_64_v3.cpp)
  endif()
  if(GRAINTWIN_X86_64_V3_BUILT AND GRAINTWIN_X86_64_V3_RUN EQUAL 0)
    message(STATUS "graintwin: compiling for x86-64-v3 (AVX2, FMA)")
    add_compile_options(-march=x86-64-v3)
  else()
    message(STATUS "graintwin: this machine or compiler lacks x86-64-v3: baseline instruction set")
  endif()
elseif(NOT GRAINTWIN_CPU STREQUAL "baseline")
  message(FATAL_ERROR "GRAINTWIN_CPU is '${GRAINTWIN_CPU}': expected baseline, auto or native")
endif()
