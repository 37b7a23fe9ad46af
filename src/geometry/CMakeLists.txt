# STL I/O, voxelisation to inside fractions, USP vessel/paddle and die/punch shapes.
tabletsim_library(geometry
  SOURCES Stl.cpp Voxelise.cpp UspGeometry.cpp
  DEPENDS tabletsim::core
  OPENMP)
