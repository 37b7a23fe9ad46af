# Whole-case tests: the tutorials and utilities as a user runs them.
foreach(t quickstart checkCaseTypo checkCaseStability cloneCase coning tablet)
  add_test(NAME case.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(case.${t} PROPERTIES TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
endforeach()
# The coning case runs the tutorial, a continued and an uninterrupted run, and a 2-rank one.
set_tests_properties(case.coning PROPERTIES TIMEOUT 900)
# The tablet case presses a tablet, spins a flow up and couples the two, then continues.
set_tests_properties(case.tablet PROPERTIES TIMEOUT 900)
