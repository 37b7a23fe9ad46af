cmake_minimum_required(VERSION 3.25)
project(tabletsim VERSION 0.1.0 LANGUAGES C CXX)

# AddressSanitizer and UndefinedBehaviorSanitizer on our own code (tests/sanitize.sh).
option(TABLETSIM_SANITIZE "build with -fsanitize=address,undefined (at -O1 -g1)" OFF)

# Release by default: the solvers are useless at -O0 (sanitized: RelWithDebInfo, at -O1 below).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  if(TABLETSIM_SANITIZE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  else()
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt stays scalar in vectorised loops unless errno is off (DESIGN.md §5b).
add_compile_options($<$<CONFIG:Release>:-fno-math-errno>)
# The kernels are built for the machine that runs them (AVX2/AVX-512 where present).
option(TABLETSIM_NATIVE "compile for this machine's instruction set (-march=native)" ON)
if(TABLETSIM_NATIVE)
  add_compile_options(-march=native)
endif()

# Every target built here is ours: the third-party libraries (LIGGGHTS, Open MPI, VTK,
# yaml-cpp, GoogleTest) are prebuilt Debian packages and stay unsanitized. -O1 keeps the
# sanitized tests a few times slower than Release, not tens of times; line tables (-g1) are
# all a report needs, and they and -fno-tree-pta compile the LBM kernels 2.5 times faster.
if(TABLETSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      "$<$<CONFIG:Release,RelWithDebInfo>:-O1;-g1;-fno-tree-pta>")
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(TabletsimDependencies)
include(TabletsimVersion)

enable_testing()
add_subdirectory(src)
add_subdirectory(utilities)
add_subdirectory(bench)
add_subdirectory(tests)
