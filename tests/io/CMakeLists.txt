tabletsim_test(ioTests
  SOURCES ChecksumTest.cpp CsvWriterTest.cpp PvdCollectionTest.cpp StateFileTest.cpp
          TimeFolderTest.cpp VtkWritersTest.cpp
  DEPENDS tabletsim::io)
vtk_module_autoinit(TARGETS ioTests MODULES VTK::IOXML VTK::IOParallelXML)

# Initialises MPI itself; discovered as a 1-rank test and also run on 2 ranks below.
tabletsim_test(ioMpiTests
  SOURCES ParallelImageDataTest.cpp
  DEPENDS tabletsim::io)
vtk_module_autoinit(TARGETS ioMpiTests MODULES VTK::IOXML VTK::IOParallelXML)
if(MPIEXEC_EXECUTABLE)
  add_test(NAME ioMpiTests.twoRanks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS}
                   $<TARGET_FILE:ioMpiTests> ${MPIEXEC_POSTFLAGS})
  # Containers and CI often run as root, and may have fewer cores than ranks.
  set_tests_properties(ioMpiTests.twoRanks PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
    PROCESSORS 2 LABELS unit)
endif()
