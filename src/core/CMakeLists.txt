tabletsim_library(core
  SOURCES Dict.cpp
  DEPENDS yaml-cpp)
