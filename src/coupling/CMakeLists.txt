# Particles in the flow (issue 14): PSM particles over the lattice's solid, the fluid's loads on
# LIGGGHTS' particles, and the verification cases built from them.
tabletsim_library(coupling
  SOURCES SphereOverlap.cpp ParticleOverlay.cpp BondedBody.cpp DragClosure.cpp UnresolvedCoupling.cpp FluidLoads.cpp InnerInertia.cpp ResolvedCoupling.cpp SphereBed.cpp SphereArray.cpp SettlingSphere.cpp
  DEPENDS tabletsim::lbm tabletsim::dem
  OPENMP)
