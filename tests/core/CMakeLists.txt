tabletsim_test(coreTests
  SOURCES DictTest.cpp TimeNameTest.cpp LogTest.cpp TimeLoopTest.cpp
  DEPENDS tabletsim::core)
