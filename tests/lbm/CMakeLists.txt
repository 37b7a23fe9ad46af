tabletsim_test(lbmTests
  SOURCES FlowKernelTest.cpp VesselMassTest.cpp
  DEPENDS tabletsim::lbm tabletsim::geometry)
