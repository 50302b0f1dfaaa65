# Boundaries: the rotating drum wall and its end caps (thesis 3.2, B.2.2), plane walls.
add_library(drumdem_boundary STATIC drum.cpp plane_wall.cpp wall_layer.cpp)
target_link_libraries(drumdem_boundary PUBLIC drumdem_contact)
