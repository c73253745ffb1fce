aclight_add_test(test_synthetic synthetic_test.cpp)
# `synth assets` (docs/assets.md "Synthetic assets"): the library generator, and the CLI walked
# over every record it writes.
aclight_add_test(test_synthetic_assets synthetic_assets_test.cpp synth_assets_cli_test.cpp)
target_link_libraries(test_synthetic_assets PRIVATE nlohmann_json::nlohmann_json)
if(TARGET aclight_cli)
  add_dependencies(test_synthetic_assets aclight_cli)
  target_compile_definitions(test_synthetic_assets PRIVATE ACLIGHT_CLI="$<TARGET_FILE:aclight_cli>")
endif()
