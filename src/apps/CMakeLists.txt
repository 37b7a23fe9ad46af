# Thin mains: each reads like the algorithm, one call per step into the libraries.
add_executable(compactTablet compactTablet.cpp)
target_link_libraries(compactTablet PRIVATE tabletsim::dem tabletsim::core)

add_executable(spinUpFlow spinUpFlow.cpp)
target_link_libraries(spinUpFlow PRIVATE tabletsim::flow tabletsim::core)

add_executable(strengthTest strengthTest.cpp)
target_link_libraries(strengthTest PRIVATE tabletsim::dem tabletsim::core)

add_executable(dissolveTablet dissolveTablet.cpp)
target_link_libraries(dissolveTablet PRIVATE tabletsim::dissolution tabletsim::core)
