# Every dependency comes from a Debian 12 package; a missing one names that package.
function(tabletsim_missing what package)
  message(FATAL_ERROR "tabletsim: ${what} not found. Install it with:\n"
                      "  apt-get install --no-install-recommends ${package}\n"
                      "(./Allrun does this for you.)")
endfunction()

find_package(MPI COMPONENTS C CXX QUIET)
if(NOT MPI_CXX_FOUND)
  tabletsim_missing("Open MPI" "libopenmpi-dev openmpi-bin")
endif()

find_package(yaml-cpp CONFIG QUIET)
if(NOT yaml-cpp_FOUND)
  tabletsim_missing("yaml-cpp" "libyaml-cpp-dev")
endif()

find_package(VTK 9.1 CONFIG QUIET COMPONENTS CommonCore CommonDataModel IOXML IOParallelXML)
if(NOT VTK_FOUND)
  tabletsim_missing("VTK 9.1" "libvtk9-dev")
endif()

find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  tabletsim_missing("GoogleTest" "libgtest-dev")
endif()

find_package(OpenMP QUIET COMPONENTS CXX)

# LIGGGHTS ships neither a CMake nor a pkg-config file (DESIGN.md §5).
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
  tabletsim_missing("LIGGGHTS (liggghts/lammps.h, libliggghts)" "libliggghts-dev")
endif()
file(REAL_PATH "${LIGGGHTS_LIBRARY}" _liggghts_real)
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+$" LIGGGHTS_VERSION "${_liggghts_real}")
if(NOT LIGGGHTS_VERSION)
  set(LIGGGHTS_VERSION "unknown")
endif()
add_library(tabletsim::liggghts INTERFACE IMPORTED)
target_include_directories(tabletsim::liggghts SYSTEM INTERFACE ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(tabletsim::liggghts INTERFACE ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)

message(STATUS "tabletsim: MPI ${MPI_CXX_VERSION}, yaml-cpp ${yaml-cpp_VERSION}, "
               "VTK ${VTK_VERSION}, LIGGGHTS ${LIGGGHTS_VERSION}")
