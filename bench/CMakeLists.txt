# Shared scenes (the settled bed) and the step benchmark.
add_library(drumdem_scenes STATIC scenes.cpp)
target_include_directories(drumdem_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_scenes PUBLIC drumdem_sim)
# Settled beds are cached in the build tree, keyed by n and the parameters.
target_compile_definitions(drumdem_scenes PRIVATE DRUMDEM_SCENE_CACHE_DIR="${CMAKE_BINARY_DIR}/scene-cache")

add_executable(drumdem_bench bench_step.cpp)
target_link_libraries(drumdem_bench PRIVATE drumdem_scenes benchmark::benchmark)

add_executable(drumdem_bed_report bed_report.cpp)
target_link_libraries(drumdem_bed_report PRIVATE drumdem_scenes)

# The settled 3D drum slice turning (drumdem bench --case cascading-3d).
add_library(drumdem_drum_scene STATIC drum_scene.cpp large_drum.cpp lammps_export.cpp)
target_include_directories(drumdem_drum_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_drum_scene PUBLIC drumdem_scenes drumdem_scenario drumdem_io)
target_compile_definitions(drumdem_drum_scene PRIVATE DRUMDEM_SCENE_CACHE_DIR="${CMAKE_BINARY_DIR}/scene-cache")

# Wet (JKR + Thornton 1991) against dry contact laws on the same bed (bench/wet_vs_dry.sh).
add_executable(drumdem_wet_vs_dry wet_vs_dry.cpp)
target_link_libraries(drumdem_wet_vs_dry PRIVATE drumdem_scenes)
# A wet turning granulator bed (a run's checkpoint) against the same bed dry (bench/granulator_wet_vs_dry.sh).
add_executable(drumdem_granulator_wet_vs_dry granulator_wet_vs_dry.cpp)
target_link_libraries(drumdem_granulator_wet_vs_dry PRIVATE drumdem_scenario drumdem_granulation)
# The settled drum in the order its settle left against cell order (bench/resort_cost.sh).
add_executable(drumdem_resort_cost resort_cost.cpp)
target_link_libraries(drumdem_resort_cost PRIVATE drumdem_drum_scene)
