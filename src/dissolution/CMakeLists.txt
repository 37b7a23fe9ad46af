tabletsim_library(dissolution
  SOURCES DissolutionSettings.cpp
  DEPENDS tabletsim::core)
