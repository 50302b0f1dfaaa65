# Rotating drums end to end: the thesis's checks on settled beds (3.3.2,
# 3.3.3), solid-body start, centrifuging, escapes (tests/drum/), and the
# drumdem binary's resume and error paths (tests/cli/). Included from
# tests/CMakeLists.txt.
include(GoogleTest)
add_executable(drumdem_drum_tests
  ${CMAKE_CURRENT_LIST_DIR}/drum/test_equilibrium.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drum/test_drum_motion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drum/test_escape.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drum/test_drum_slots.cpp
)
target_include_directories(drumdem_drum_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_compile_definitions(drumdem_drum_tests PRIVATE DRUMDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(drumdem_drum_tests PRIVATE drumdem_run GTest::gtest_main)
gtest_discover_tests(drumdem_drum_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The CLI tests need the binary (and build it when run through `make`).
add_test(NAME cli.resume_after_sigkill
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/resume_test.sh $<TARGET_FILE:drumdem>)
add_test(NAME cli.bad_scenarios
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/bad_scenarios.sh $<TARGET_FILE:drumdem>)
add_test(NAME cli.info_settle
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/info_settle_test.sh $<TARGET_FILE:drumdem> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.run_directory
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/run_directory_test.sh $<TARGET_FILE:drumdem>)
add_test(NAME cli.analyze
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/analyze_test.sh $<TARGET_FILE:drumdem> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.analyze_3d
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/analyze_3d_test.sh $<TARGET_FILE:drumdem> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.fuzz_runs_sample
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/fuzz_runs_sample.sh $<TARGET_FILE:drumdem> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.kill_anywhere
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/kill_anywhere_test.sh $<TARGET_FILE:drumdem> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.faults COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/faults_test.sh $<TARGET_FILE:drumdem>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # libgomp's GOMP_SPINCOUNT (src/cli/wait_policy.cpp)
  add_test(NAME cli.wait_policy COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/wait_policy_test.sh $<TARGET_FILE:drumdem>)
  set_tests_properties(cli.wait_policy PROPERTIES TIMEOUT 300)
endif()
add_test(NAME cli.fuzz_seeds
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli/fuzz_seeds_test.sh $<TARGET_FILE:drumdem> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.resume_after_sigkill cli.bad_scenarios cli.run_directory cli.analyze cli.analyze_3d
                     cli.fuzz_runs_sample cli.kill_anywhere cli.faults cli.fuzz_seeds cli.info_settle PROPERTIES TIMEOUT 300)
add_dependencies(drumdem_drum_tests drumdem)
