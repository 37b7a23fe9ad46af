tabletsim_test(demTests
  SOURCES DemSettingsTest.cpp TwoSphereTest.cpp BondTest.cpp TabletGeometryTest.cpp
  DEPENDS tabletsim::dem)
# The pureApi tutorial's -test variant: outputs, count and mass conserved, a plastic curve,
# restart from the poured bed, 2 ranks against 1.
add_test(NAME compactionPureApi
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compaction.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(compactionPureApi PROPERTIES TIMEOUT 1800 ENVIRONMENT "OMP_NUM_THREADS=1")
# A bonded tablet: shape kept out of the die, diametral strength dry and wet, slumps without bonds.
add_test(NAME bondedTablet
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bondedTablet.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(bondedTablet PROPERTIES TIMEOUT 1800 ENVIRONMENT "OMP_NUM_THREADS=1")
