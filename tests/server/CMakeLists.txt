aeroel_test(progress_test unit progress_test.cc LIBS aeroel_cli)

# Runs the real binary, so it must be built first.
aeroel_test(cli_test service cli_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE AEROEL_BINARY="$<TARGET_FILE:aeroel>")
add_dependencies(cli_test aeroel)

# The daemon end to end: a real aeroeld on 127.0.0.1, a temporary database, real HTTP.
aeroel_test(service_test service service_test.cc
            LIBS PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_include_directories(service_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(service_test PRIVATE AEROELD_BINARY="$<TARGET_FILE:aeroeld>"
                                                AEROEL_BINARY="$<TARGET_FILE:aeroel>")
add_dependencies(service_test aeroeld aeroel)
