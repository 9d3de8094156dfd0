# The terrain component: surfaces, builders, sphere queries and the terrain files.
groove_add_unit_test(terrain_test
  SOURCES terrain_test.cpp
  DEPS groove::terrain groove::test_support)
