# The module graph (docs/architecture.md): every #include of src/, include/ and tools/ follows
# the area table; a new edge against the data flow fails this test.
add_test(NAME module_graph
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_module_graph.py ${PROJECT_SOURCE_DIR})
