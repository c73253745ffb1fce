file(GLOB ACLIGHT_SKY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
aclight_add_test(test_sky ${ACLIGHT_SKY_TESTS})
target_link_libraries(test_sky PRIVATE nlohmann_json::nlohmann_json)
# SkyCli runs the aclight program (skipped when the tools are not built).
if(TARGET aclight_cli)
  add_dependencies(test_sky aclight_cli)
endif()
