# The DEM module: settings readers, contact models by name, the LIGGGHTS driver and compaction.
tabletsim_library(dem
  SOURCES DemSettings.cpp ContactLaw.cpp EepaContact.cpp HertzContact.cpp HookeHysteresisContact.cpp
          Liggghts.cpp ParticleContacts.cpp ParallelBond.cpp BondNetwork.cpp Compaction.cpp CompactionRun.cpp StrengthTest.cpp Heckel.cpp TabletGeometry.cpp
  DEPENDS tabletsim::core tabletsim::geometry tabletsim::io tabletsim::liggghts)
