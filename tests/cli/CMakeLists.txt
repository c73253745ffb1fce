# The CLI's conventions across subcommands (docs/cli.md): bad input, exit codes, stdout/stderr.
aclight_add_test(test_cli bad_input_test.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
# The tests run the aclight program (skipped when the tools are not built).
if(TARGET aclight_cli)
  add_dependencies(test_cli aclight_cli)
endif()
