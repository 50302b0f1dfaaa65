# Granulation: spray zones, wetting and drying, bonds, granules (thesis chapter 6).
include(GoogleTest)
add_executable(drumdem_granulation_tests
  ${CMAKE_CURRENT_LIST_DIR}/granulation/test_spray.cpp
  ${CMAKE_CURRENT_LIST_DIR}/granulation/test_granules.cpp
  ${CMAKE_CURRENT_LIST_DIR}/granulation/test_bonds.cpp
)
target_include_directories(drumdem_granulation_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(drumdem_granulation_tests PRIVATE drumdem_scenario drumdem_granulation GTest::gtest_main)
gtest_discover_tests(drumdem_granulation_tests DISCOVERY_TIMEOUT 60)
