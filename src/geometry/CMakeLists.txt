add_library(seiche_geometry shapes.cpp lattice.cpp walls.cpp obstacles.cpp wall_surface.cpp proximity.cpp)
target_link_libraries(seiche_geometry PUBLIC seiche_core PRIVATE seiche_warnings)
