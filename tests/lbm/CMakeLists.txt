tabletsim_test(lbmTests
  SOURCES FlowKernelTest.cpp VesselMassTest.cpp RotatingCylinderTest.cpp
  DEPENDS tabletsim::lbm tabletsim::geometry)
