tabletsim_test(analysisTests
  SOURCES ProfileTest.cpp SimilarityTest.cpp BootstrapTest.cpp FitTest.cpp DescriptorsTest.cpp
  DEPENDS tabletsim::analysis)
target_compile_definitions(analysisTests PRIVATE ANALYSIS_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The executable as a user runs it: the numbers of issue 5, acceptance item 2, and the tutorial.
add_test(NAME analysis.compareProfiles
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compareProfiles.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:compareProfiles>)
set_tests_properties(analysis.compareProfiles PROPERTIES TIMEOUT 60)
