# One library per module, linked only downward (ARCHITECTURE.md):
# core <- model <- state <- contact <- neighbor, boundary <- sim <- granulation <- io <- scenario <- analysis <- run <- cli
add_library(drumdem_core INTERFACE)
target_include_directories(drumdem_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(drumdem_model STATIC model/model.cpp model/time_step.cpp)
target_link_libraries(drumdem_model PUBLIC drumdem_core)

add_library(drumdem_state STATIC state/particles.cpp state/pair_list.cpp state/page_vector.cpp)
target_link_libraries(drumdem_state PUBLIC drumdem_core)

add_library(drumdem_contact STATIC contact/law_registry.cpp contact/pair_driver.cpp)
target_link_libraries(drumdem_contact PUBLIC drumdem_model drumdem_state fmt::fmt)

add_library(drumdem_neighbor STATIC neighbor/verlet.cpp neighbor/resort.cpp)
target_link_libraries(drumdem_neighbor PUBLIC drumdem_contact OpenMP::OpenMP_CXX)

add_subdirectory(boundary)

add_library(drumdem_sim STATIC sim/step.cpp sim/diagnosis.cpp sim/contact_forces.cpp sim/drum_slots.cpp)
target_link_libraries(drumdem_sim PUBLIC drumdem_contact drumdem_neighbor drumdem_boundary fmt::fmt OpenMP::OpenMP_CXX)

# Spray zones, wetting, bonds and granules (thesis chapter 6).
add_library(drumdem_granulation STATIC granulation/wetting.cpp granulation/bonds.cpp granulation/granules.cpp
                                       granulation/granulation.cpp)
target_link_libraries(drumdem_granulation PUBLIC drumdem_sim fmt::fmt OpenMP::OpenMP_CXX)

add_subdirectory(io)
add_subdirectory(scenario)
add_subdirectory(analysis)
add_subdirectory(render)
add_subdirectory(run)
add_subdirectory(cli)
