include(GoogleTest)
# One GoogleTest executable per module, mirroring src/.
function(tabletsim_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main)
  # Shared helpers: tests/support/TestSupport.h.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE TABLETSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             TABLETSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit)
  set_property(GLOBAL APPEND PROPERTY TABLETSIM_UNIT_TESTS ${name})
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(dem)
add_subdirectory(cases)
add_subdirectory(lbm)
add_subdirectory(flow)
add_subdirectory(coupling)
add_subdirectory(dissolution)
add_subdirectory(analysis)

# The GoogleTest executables alone (ctest -L unit runs them): what tests/sanitize.sh builds.
get_property(_unit_tests GLOBAL PROPERTY TABLETSIM_UNIT_TESTS)
add_custom_target(unitTests)
add_dependencies(unitTests ${_unit_tests})
