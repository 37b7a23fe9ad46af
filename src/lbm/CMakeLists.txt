tabletsim_library(lbm
  SOURCES FluidSettings.cpp Kernels.cpp StabilityMap.cpp
  DEPENDS tabletsim::core)
if(OpenMP_CXX_FOUND)
  target_link_libraries(tabletsim_lbm PUBLIC OpenMP::OpenMP_CXX)
endif()
