# Physics tests: analytical contact mechanics and step-pipeline invariants.
# Included from tests/CMakeLists.txt.
include(GoogleTest)
add_executable(drumdem_physics_tests
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_hertz_impact.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_thornton_plastic.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_oblique_impact.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_mindlin_cycles.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_restitution_damping.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_sliding_friction.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_jkr.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_thornton_adhesive.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim/test_rolling_incline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim/test_newton_third_and_2d.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model/test_critical_time_step.cpp
  ${CMAKE_CURRENT_LIST_DIR}/core/test_fast_math.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_lanes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim/test_contact_forces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact/test_rolling.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim/test_energy.cpp
)
target_include_directories(drumdem_physics_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(drumdem_physics_tests PRIVATE drumdem_sim GTest::gtest_main)
gtest_discover_tests(drumdem_physics_tests DISCOVERY_TIMEOUT 60)
