tabletsim_test(geometryTests
  SOURCES StlTest.cpp VoxeliseTest.cpp UspGeometryTest.cpp
  DEPENDS tabletsim::geometry)
