# Boundaries: the rotating drum wall and its end caps (thesis 3.2, B.2.2).
add_library(drumdem_boundary STATIC drum.cpp wall_layer.cpp)
target_link_libraries(drumdem_boundary PUBLIC drumdem_contact)
