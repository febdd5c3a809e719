cmake_minimum_required(VERSION 3.25)
project(aeroel VERSION 0.1.0 LANGUAGES CXX)

# Release with -O3 unless the caller chooses otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(AEROEL_NATIVE "Compile with -march=native" OFF)
add_compile_options(-Wall -Wextra)
if(AEROEL_NATIVE)
  add_compile_options(-march=native)
endif()

# Every dependency is a Debian 12 package (scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
# The service's libraries. cpp-httplib is a compiled library in Debian: its pkg-config flags
# carry the CPPHTTPLIB_* definitions it was built with, which change the layout of its
# classes, so everything that includes httplib.h links PkgConfig::HTTPLIB.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

enable_testing()

add_subdirectory(solver)
add_subdirectory(api)
add_subdirectory(db)
add_subdirectory(server)
# The libraries other than the solver compile as unity builds (each target's sources in
# batches of 8), as the sanitizer build does, which takes minutes off a clean build; the
# solver keeps a translation unit per file.
set_target_properties(aeroel_api aeroel_db aeroel_cli aeroel_service PROPERTIES UNITY_BUILD ON)
add_subdirectory(bench)
add_subdirectory(tests)
