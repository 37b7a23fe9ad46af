tabletsim_test(couplingTests
  SOURCES SphereOverlapTest.cpp ParticleOverlayTest.cpp BondedBodyTest.cpp SphereArrayTest.cpp SphereBedTest.cpp SphereShearTest.cpp SettlingSphereTest.cpp ResolvedCouplingTest.cpp UnresolvedCouplingTest.cpp
  DEPENDS tabletsim::coupling)
