seiche_add_test(test_geometry
  SOURCES test_lattice.cpp test_walls.cpp test_proximity.cpp test_obstacles.cpp
  LIBS seiche_geometry)
