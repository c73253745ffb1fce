cmake_minimum_required(VERSION 3.25)
project(aclight VERSION 0.1.0 LANGUAGES C CXX)

# aclight: the retail Asheron's Call sky, time of day, fog and Lambert lighting, exactly.
# Layout and contracts: docs/architecture.md and docs/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Tests, benchmarks and the CLI build by default only when aclight is the top-level project, so a
# client that adds it with add_subdirectory/FetchContent gets the libraries alone.
option(ACLIGHT_BUILD_GL "Build the EGL/OpenGL renderer (aclight_gl)" ON)
option(ACLIGHT_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(ACLIGHT_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(ACLIGHT_BUILD_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(ACLIGHT_BUILD_TOOLS "Build the aclight command-line program" ${PROJECT_IS_TOP_LEVEL})
option(ACLIGHT_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(ACLIGHT_CLI_UNITY "Compile the CLI's subcommands in unity batches (faster clean builds)" ON)
option(ACLIGHT_TEST_UNITY "Compile each test program's sources in unity batches (faster clean builds)" ON)
set(ACLIGHT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

include(GNUInstallDirs)
include(cmake/Embed.cmake)

# The CPU reference must not fuse multiply-adds: the operation order written beside the code is
# the definition, and the GLSL path (llvmpipe does not fuse either) matches it bit for bit.
add_compile_options(-ffp-contract=off)
set(ACLIGHT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12's -Wrestrict misfires inside libstdc++'s std::string concatenation at -O3 (GCC bug
  # 105651, fixed in 13); it reports the library, not this code.
  list(APPEND ACLIGHT_WARNINGS -Wno-restrict)
endif()
if(ACLIGHT_WERROR)
  list(APPEND ACLIGHT_WARNINGS -Werror)
endif()

if(ACLIGHT_SANITIZE)
  add_compile_options(-fsanitize=${ACLIGHT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ACLIGHT_SANITIZE})
  # The sanitizer builds compile the Highway kernels for the static (baseline) target only:
  # clang's UBSan over every per-target copy cost ~100 s of the 2-core CI build. The kernels keep
  # ASan and UBSan there; the release build's tests compare every target against the scalar
  # reference (docs/building.md "Build time").
  add_compile_definitions(HWY_COMPILE_ONLY_STATIC=1)
endif()

# In the sanitizer build, code that only drives the library (the CLI's argument handling and
# printing, the test programs' assertions and fixtures) compiles at -O0: CLI11's inline code and
# gtest-heavy files were most of that build's time. Every sanitizer check stays on, and the
# library itself keeps the build's optimisation.
function(aclight_sanitizer_build_at_O0 target)
  if(ACLIGHT_SANITIZE)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(hwy REQUIRED)
find_package(PNG REQUIRED)

# Core library: no GL dependency. Each area adds its sources in src/<area>/CMakeLists.txt.
add_library(aclight)
add_library(aclight::aclight ALIAS aclight)
target_include_directories(aclight PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(aclight PRIVATE ${ACLIGHT_WARNINGS})
# Hidden by default: libaclight.so (cmake/Package.cmake) exports only what the public headers mark
# ACLIGHT_API (include/aclight/export.hpp, aclight.h), not internal helpers (docs/install.md).
set_target_properties(aclight PROPERTIES C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
                                         VISIBILITY_INLINES_HIDDEN ON)
# nlohmann_json is header-only and used only inside src/: a build-interface dependency, so the
# installed package does not ask its consumers to have it.
target_link_libraries(aclight PRIVATE ZLIB::ZLIB $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> hwy::hwy
                              PUBLIC Threads::Threads)

file(GLOB ACLIGHT_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
foreach(area IN LISTS ACLIGHT_AREAS)
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

if(ACLIGHT_BUILD_TOOLS)
  add_subdirectory(tools/aclight)
endif()

if(ACLIGHT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)  # the module graph and reference scripts
  include(GoogleTest)
  # aclight_test_program(NAME): what every GoogleTest program shares, whether aclight_add_test
  # makes it or an area with its own environment (tests/gpu, tests/interior) does.
  function(aclight_test_program name)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
    aclight_sanitizer_build_at_O0(${name})
    # Each test file is mostly the parse of gtest and the library's headers: compiled a batch at
    # a time, a clean build parses them once per batch instead of once per file (docs/building.md
    # "Build time"). A file's helpers live in `namespace ACLIGHT_TEST_LOCAL`: a name unique to the
    # file in a unity batch (so two files' helpers of one name do not meet), empty otherwise (the
    # anonymous namespace).
    if(ACLIGHT_TEST_UNITY)
      set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8
                                               UNITY_BUILD_UNIQUE_ID ACLIGHT_TEST_LOCAL)
    else()
      target_compile_definitions(${name} PRIVATE ACLIGHT_TEST_LOCAL=)
    endif()
    if(ACLIGHT_SANITIZE)
      # Exhaustive sweeps run a stated fraction of their cases (tests/support/sanitizer_build.hpp).
      target_compile_definitions(${name} PRIVATE ACLIGHT_SANITIZER_BUILD=1)
    endif()
  endfunction()
  # aclight_add_test(NAME src...): one GoogleTest executable per area, cases registered in CTest.
  function(aclight_add_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE aclight GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE ACLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               ACLIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")
    aclight_test_program(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endfunction()
  file(GLOB ACLIGHT_TEST_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*)
  foreach(area IN LISTS ACLIGHT_TEST_AREAS)
    if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
      add_subdirectory(${area})
    endif()
  endforeach()
endif()

if(ACLIGHT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(ACLIGHT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# The same warnings for the code that drives the library: every target the test, benchmark and
# fuzz directories define (the library and CLI set them where they are defined).
function(aclight_warn_targets_in dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type MATCHES "EXECUTABLE|LIBRARY" AND NOT type STREQUAL "INTERFACE_LIBRARY")
      target_compile_options(${t} PRIVATE ${ACLIGHT_WARNINGS})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    aclight_warn_targets_in(${sub})
  endforeach()
endfunction()
get_property(ACLIGHT_SUBDIRS DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS ACLIGHT_SUBDIRS)
  if(dir MATCHES "^${PROJECT_SOURCE_DIR}/(tests/|bench$|fuzz$)")
    aclight_warn_targets_in(${dir})
  endif()
endforeach()

# Install rules, the shared library and the CMake/pkg-config package (cmake/Package.cmake); after
# every area so that all targets and sources exist.
include(cmake/Package.cmake)
