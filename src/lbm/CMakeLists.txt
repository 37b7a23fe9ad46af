# D3Q19 flow: kernel, collision operators, settings, stability map.
tabletsim_library(lbm
  SOURCES FluidSettings.cpp Kernels.cpp StabilityMap.cpp
  DEPENDS tabletsim::core
  OPENMP)
