# One library per concern (DESIGN.md §3); src/apps holds only thin mains.
function(tabletsim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(tabletsim_${name} ${ARG_SOURCES})
  add_library(tabletsim::${name} ALIAS tabletsim_${name})
  target_include_directories(tabletsim_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(tabletsim_${name} PUBLIC ${ARG_DEPENDS})
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(apps)
