tabletsim_test(lbmTests
  SOURCES FlowKernelTest.cpp VesselMassTest.cpp RotatingCylinderTest.cpp BoundaryTest.cpp MomentumBudgetTest.cpp
  DEPENDS tabletsim::lbm tabletsim::geometry)
