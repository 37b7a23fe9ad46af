# STL I/O, voxelisation to inside fractions, USP vessel/paddle and die/punch shapes.
tabletsim_library(geometry
  SOURCES Stl.cpp Voxelise.cpp UspGeometry.cpp
  DEPENDS tabletsim::core)
if(OpenMP_CXX_FOUND)
  target_link_libraries(tabletsim_geometry PRIVATE OpenMP::OpenMP_CXX)
endif()
