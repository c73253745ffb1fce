# The module graph (docs/architecture.md): every #include of src/, include/ and tools/ follows
# the area table; a new edge against the data flow fails this test.
add_test(NAME module_graph
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_module_graph.py ${PROJECT_SOURCE_DIR})
# Citations (docs/README.md "Citations"): nothing cites the design contract or spec files, which
# are not in the repository.
add_test(NAME doc_citations
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.py ${PROJECT_SOURCE_DIR})
