aeroel_test(progress_test unit progress_test.cc LIBS aeroel_cli)

# Runs the real binary, so it must be built first.
aeroel_test(cli_test service cli_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE AEROEL_BINARY="$<TARGET_FILE:aeroel>")
add_dependencies(cli_test aeroel)
