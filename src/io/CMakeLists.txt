tabletsim_library(io
  SOURCES AtomicFile.cpp Checksum.cpp CsvWriter.cpp PvdCollection.cpp StateFile.cpp Text.cpp
          TimeFolder.cpp VtkReaders.cpp VtkWriters.cpp
  DEPENDS tabletsim::core VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML
          MPI::MPI_CXX)
# None of these VTK modules has object-factory overrides today; autoinit keeps it right if one
# is added (e.g. a rendering module).
vtk_module_autoinit(TARGETS tabletsim_io
  MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML)
