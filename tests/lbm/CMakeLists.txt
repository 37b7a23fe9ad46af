tabletsim_test(lbmTests
  SOURCES FlowKernelTest.cpp
  DEPENDS tabletsim::lbm)
