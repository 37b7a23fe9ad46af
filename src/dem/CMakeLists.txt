tabletsim_library(dem
  SOURCES DemSettings.cpp
  DEPENDS tabletsim::core)
