tabletsim_test(dissolutionTests
  SOURCES DissolveTabletTest.cpp
  DEPENDS tabletsim::dissolution)
