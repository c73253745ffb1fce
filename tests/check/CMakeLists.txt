# The whole-dat check (docs/check.md): the library on dats made here, and the CLI run as a user
# would (tests/support/cli_runner.hpp, which needs the built aclight program).
aclight_add_test(test_check dat_check_test.cpp check_cli_test.cpp synth_assets_check_test.cpp)
target_link_libraries(test_check PRIVATE nlohmann_json::nlohmann_json)
if(TARGET aclight_cli)
  add_dependencies(test_check aclight_cli)
  target_compile_definitions(test_check PRIVATE ACLIGHT_CLI="$<TARGET_FILE:aclight_cli>")
endif()
