# Neighbour list and step-pipeline tests (tests/neighbor/).
include(GoogleTest)
add_executable(drumdem_neighbor_tests ${CMAKE_CURRENT_SOURCE_DIR}/neighbor/test_pair_list.cpp)
target_link_libraries(drumdem_neighbor_tests PRIVATE drumdem_sim GTest::gtest_main)
gtest_discover_tests(drumdem_neighbor_tests)

# Re-sorting during a run (neighbor/resort.hpp): the renumbered state, the
# runs with and without it, their determinism and their frames.
add_executable(drumdem_resort_tests ${CMAKE_CURRENT_SOURCE_DIR}/neighbor/test_resort.cpp)
target_include_directories(drumdem_resort_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drumdem_resort_tests PRIVATE drumdem_run GTest::gtest_main)
gtest_discover_tests(drumdem_resort_tests DISCOVERY_TIMEOUT 60)
