# Boundary (drum wall, end caps) and initial-fill tests. Included from tests/CMakeLists.txt.
include(GoogleTest)
add_executable(drumdem_boundary_tests
  ${CMAKE_CURRENT_LIST_DIR}/boundary/test_drum.cpp
  ${CMAKE_CURRENT_LIST_DIR}/boundary/test_drum_shape.cpp
  ${CMAKE_CURRENT_LIST_DIR}/boundary/test_wall_layer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scenario/test_fill.cpp
)
target_include_directories(drumdem_boundary_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(drumdem_boundary_tests PRIVATE drumdem_boundary drumdem_scenario GTest::gtest_main)
gtest_discover_tests(drumdem_boundary_tests DISCOVERY_TIMEOUT 60)
