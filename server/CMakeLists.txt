# The `aeroel` command line. Its pieces live in a library so that tests can link them.
add_library(aeroel_cli
  cli.cc
  output_files.cc
  progress.cc
  run_case.cc
  run_structure.cc
)
target_link_libraries(aeroel_cli PUBLIC aeroel_api)

add_executable(aeroel aeroel_main.cc)
target_link_libraries(aeroel PRIVATE aeroel_cli)
