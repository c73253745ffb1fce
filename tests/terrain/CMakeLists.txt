aclight_add_test(test_terrain terrain_test.cpp)
# The independent Python reference recomputes every number terrain_test.cpp pastes from it.
add_test(NAME terrain_reference
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/terrain_reference.py
          --check ${CMAKE_CURRENT_SOURCE_DIR}/terrain_test.cpp)
