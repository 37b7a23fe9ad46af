# The git revision goes into a header that is rewritten only when it changes, so a
# rebuild with nothing changed compiles nothing.
set(TABLETSIM_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(tabletsim_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${TABLETSIM_GENERATED_DIR}/tabletsim/GitRevision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/WriteGitRevision.cmake
  BYPRODUCTS ${TABLETSIM_GENERATED_DIR}/tabletsim/GitRevision.h
  COMMENT "" VERBATIM)
configure_file(${CMAKE_SOURCE_DIR}/cmake/BuildInfo.h.in
               ${TABLETSIM_GENERATED_DIR}/tabletsim/BuildInfo.h @ONLY)
