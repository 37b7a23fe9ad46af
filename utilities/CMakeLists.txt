# Utilities: thin mains over the libraries, built into build/bin.
add_executable(makeUspGeometry makeUspGeometry.cpp)
target_link_libraries(makeUspGeometry PRIVATE tabletsim::geometry)

add_executable(checkCase checkCase.cpp)
target_link_libraries(checkCase PRIVATE tabletsim::flow tabletsim::geometry tabletsim::lbm tabletsim::dem tabletsim::dissolution)

add_executable(compareProfiles compareProfiles.cpp)
target_link_libraries(compareProfiles PRIVATE tabletsim::analysis)

add_executable(mapFields mapFields.cpp)
target_link_libraries(mapFields PRIVATE tabletsim::flow)

add_executable(cloneCase cloneCase.cpp)
target_link_libraries(cloneCase PRIVATE tabletsim::io)
