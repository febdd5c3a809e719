# JSON in, solver inputs out; results back out as JSON and CSV text. No file or network I/O.

# The schema is compiled in, so the binary serves the schema it validates against.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/case.schema.json AEROEL_CASE_SCHEMA)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS case.schema.json)
configure_file(case_schema.cc.in ${CMAKE_CURRENT_BINARY_DIR}/case_schema.cc @ONLY)

add_library(aeroel_api
  case.cc
  errors.cc
  json_reader.cc
  json_text.cc
  overrides.cc
  presets.cc
  structure_case.cc
  flow_case.cc
  flow_results.cc
  aeroelastic_case.cc
  aeroelastic_results.cc
  flexible_case.cc
  flexible_results.cc
  structure_results.cc
  ${CMAKE_CURRENT_BINARY_DIR}/case_schema.cc
)
target_link_libraries(aeroel_api PUBLIC aeroel_solver nlohmann_json::nlohmann_json)
