# Tests in tiers, as ctest labels: unit, verification, validation, service, benchmark.
include(GoogleTest)

# aeroel_test(NAME LABEL SOURCES... LIBS lib...)
function(aeroel_test name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(solver)
add_subdirectory(api)
add_subdirectory(db)
add_subdirectory(server)
