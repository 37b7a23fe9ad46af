tabletsim_library(analysis
  SOURCES Profile.cpp Similarity.cpp Bootstrap.cpp Distributions.cpp Msd.cpp ReleaseModels.cpp Fit.cpp
          Descriptors.cpp UspAcceptance.cpp Report.cpp Plot.cpp
  DEPENDS tabletsim::core)
