# libFuzzer targets, one per parser (fuzz_<name>.cpp), each with a seed corpus in corpus/<name>.
file(GLOB ACLIGHT_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src IN LISTS ACLIGHT_FUZZ_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE aclight)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
