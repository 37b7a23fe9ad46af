tabletsim_library(lbm
  SOURCES FluidSettings.cpp
  DEPENDS tabletsim::core)
