tabletsim_test(coreTests
  SOURCES DictTest.cpp TimeNameTest.cpp LogTest.cpp
  DEPENDS tabletsim::core)
