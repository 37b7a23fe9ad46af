tabletsim_library(core
  SOURCES Dict.cpp TimeName.cpp Log.cpp Case.cpp Application.cpp Control.cpp Decomposition.cpp Fault.cpp NumberText.cpp TimeLoop.cpp
  DEPENDS yaml-cpp MPI::MPI_CXX)
target_include_directories(tabletsim_core PUBLIC ${TABLETSIM_GENERATED_DIR})
add_dependencies(tabletsim_core tabletsim_revision)
