# Dissolution settings and the coupled run (dissolveTablet): the flow, LIGGGHTS and the coupling together.
tabletsim_library(dissolution
  SOURCES DissolutionSettings.cpp TabletSource.cpp DissolveTablet.cpp
  DEPENDS tabletsim::core tabletsim::flow tabletsim::coupling tabletsim::dem)
