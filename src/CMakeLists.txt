# One library per concern (DESIGN.md §3); src/apps holds only thin mains.
# tabletsim_library(name SOURCES ... DEPENDS ... [OPENMP]): OPENMP threads its loops when the
# compiler has OpenMP (found at the top level), and runs serial otherwise.
function(tabletsim_library name)
  cmake_parse_arguments(ARG "OPENMP" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(tabletsim_${name} ${ARG_SOURCES})
  add_library(tabletsim::${name} ALIAS tabletsim_${name})
  target_include_directories(tabletsim_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(tabletsim_${name} PUBLIC ${ARG_DEPENDS})
  if(ARG_OPENMP AND OpenMP_CXX_FOUND)
    target_link_libraries(tabletsim_${name} PUBLIC OpenMP::OpenMP_CXX)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(lbm)
add_subdirectory(dem)
add_subdirectory(flow)
add_subdirectory(coupling)
add_subdirectory(dissolution)
add_subdirectory(apps)
add_subdirectory(analysis)
