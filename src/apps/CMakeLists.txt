# Thin mains: each reads like the algorithm, one call per step into the libraries.
add_executable(compactTablet compactTablet.cpp)
target_link_libraries(compactTablet PRIVATE tabletsim::dem tabletsim::core)
