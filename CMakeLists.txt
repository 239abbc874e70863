cmake_minimum_required(VERSION 3.25)
project(Decimo VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DECIMO_BUILD_TESTS "Build the test suite" ON)
option(DECIMO_BUILD_BENCH "Build the benchmarks" ON)
option(DECIMO_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)
option(DECIMO_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

# Our own code is -Wall -Wextra clean; third-party headers come in as SYSTEM.
set(DECIMO_WARNINGS -Wall -Wextra)

find_package(OpenMesh CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp gmpxx)

if(DECIMO_FUZZ)
  # The core must be instrumented too, or the fuzzer sees no coverage.
  add_compile_options(-fsanitize=fuzzer-no-link,address)
  add_link_options(-fsanitize=address)
endif()
if(DECIMO_SANITIZE)
  # Any report is fatal, so a sanitizer finding fails its test (./test.sh --sanitize).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(app)
if(DECIMO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(DECIMO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
