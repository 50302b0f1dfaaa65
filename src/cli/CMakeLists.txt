add_executable(drumdem main.cpp info_command.cpp bench_command.cpp render_command.cpp analyze_command.cpp)
# The OpenMP spin count's default (wait_policy.cpp): a shared library whose
# initialiser must run before libgomp's. The loader runs the initialisers of
# independent libraries in reverse order of the executable's DT_NEEDED, so
# libgomp is named on the link line first (its first mention fixes its
# place), then this library. cli.wait_policy checks the effect.
add_library(drumdem_wait_policy SHARED wait_policy.cpp)
target_include_directories(drumdem_wait_policy PRIVATE ${PROJECT_SOURCE_DIR}/src)
# (GCC's libgomp only: another OpenMP runtime reads other variables.)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_libraries(drumdem PRIVATE -lgomp drumdem_wait_policy)
endif()
target_link_libraries(drumdem PRIVATE drumdem_wait_policy drumdem_run drumdem_analysis drumdem_render drumdem_scenes
                                      drumdem_drum_scene CLI11::CLI11 fmt::fmt)
set_target_properties(drumdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(drumdem PRIVATE DRUMDEM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                          DRUMDEM_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
