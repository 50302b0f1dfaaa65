add_executable(drumdem_scenario_tests scenario/test_scenario.cpp scenario/test_contact_pairs.cpp scenario/test_periodic_positions.cpp
                                      contact/test_law_registry.cpp
                                      contact/test_rolling_keys.cpp
  model/test_rigid_material.cpp)
target_include_directories(drumdem_scenario_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(drumdem_scenario_tests PRIVATE drumdem_scenario GTest::gtest_main)
gtest_discover_tests(drumdem_scenario_tests)
