tabletsim_test(coreTests
  SOURCES DictTest.cpp TimeNameTest.cpp
  DEPENDS tabletsim::core)
