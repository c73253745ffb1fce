# cmake -P script behind the csharp_binding test (tests/csharp/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../package/install_tree.cmake)

foreach(tool MCS MONO)
  if(NOT EXISTS "${${tool}}")
    message(FATAL_ERROR "${tool} not found (${${tool}}): scripts/install-deps.sh installs mono-mcs "
                        "and mono-runtime")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
aclight_install_tree(${ACLIGHT_BUILD_DIR} ${prefix})
file(REAL_PATH ${prefix}/lib lib_dir)
set(wrapper ${prefix}/share/aclight/csharp/AcLight.cs)
if(NOT EXISTS ${wrapper})
  message(FATAL_ERROR "the install tree lacks share/aclight/csharp/AcLight.cs")
endif()

# Whether this C API has the static bake (the test then checks its numbers, otherwise that the
# wrapper reports the missing entry point).
file(STRINGS ${prefix}/include/aclight/aclight.h bake_decl REGEX "aclight_bake_static_lights")
set(static_lights no)
set(layout_defs "")
if(bake_decl)
  set(static_lights yes)
  set(layout_defs -DACLIGHT_TEST_STATIC_LIGHTS)
endif()
message(STATUS "aclight_bake_static_lights in the C API: ${static_lights}")

# The C side of the ABI: offsets and sizes from the installed header.
run(${C_COMPILER} -std=c11 ${layout_defs} -I${prefix}/include ${SOURCE_DIR}/layout.c
    -o ${WORK_DIR}/layout)
run(${WORK_DIR}/layout)
file(WRITE ${WORK_DIR}/layout.txt "${RUN_OUTPUT}")

# The wrapper as a library (what a user builds), the test program against it; C# 7, no warnings.
set(mcs_flags -langversion:7 -warn:4 -warnaserror+ -debug)
set(bin ${WORK_DIR}/bin)
file(MAKE_DIRECTORY ${bin})
run(${MCS} ${mcs_flags} -target:library -out:${bin}/AcLight.dll ${wrapper})
run(${MCS} ${mcs_flags} -r:${bin}/AcLight.dll -out:${bin}/AcLightTest.exe ${SOURCE_DIR}/AcLightTest.cs)

set(args --layout ${WORK_DIR}/layout.txt --lib-dir ${lib_dir} --version ${VERSION} --scratch ${WORK_DIR}
    --static-lights ${static_lights})

# An instrumented libaclight.so needs the sanitizer runtimes first in the process (mono is not
# built with them); leaks are not checked (the runtime keeps its allocations to the end), and
# mono's own SIGSEGV handling (null references) must stay its own.
set(env "")
if(SANITIZE)
  # clang's runtime is one shared object with ASan and UBSan (and the coverage hooks of
  # -fsanitize=fuzzer-no-link); gcc's is libasan.so + libubsan.so.
  execute_process(COMMAND ${C_COMPILER} --version OUTPUT_VARIABLE compiler_version)
  if(compiler_version MATCHES "clang")
    execute_process(COMMAND ${C_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(ubsan "${asan}")
  else()
    execute_process(COMMAND ${C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${C_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  if(NOT IS_ABSOLUTE "${asan}" OR NOT EXISTS "${asan}" OR NOT IS_ABSOLUTE "${ubsan}" OR NOT EXISTS "${ubsan}")
    message(FATAL_ERROR "${C_COMPILER} names no sanitizer runtime to preload into mono "
                        "(\"${asan}\", \"${ubsan}\")")
  endif()
  set(env "LD_PRELOAD=${asan}:${ubsan}"
          "ASAN_OPTIONS=detect_leaks=0:handle_segv=0:allow_user_segv_handler=1:abort_on_error=1"
          "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif()

# 1. libaclight.so found through LD_LIBRARY_PATH (docs/c-api.md "Finding libaclight").
run(${CMAKE_COMMAND} -E env ${env} LD_LIBRARY_PATH=${lib_dir} ${MONO} --debug ${bin}/AcLightTest.exe ${args})
string(STRIP "${RUN_OUTPUT}" out)
message(STATUS "through LD_LIBRARY_PATH:\n${out}")

# 2. Through a dllmap beside AcLight.dll, no LD_LIBRARY_PATH. A dllmap applies to the assembly
# it sits beside, and the test program has one DllImport of its own (aclight_last_error).
set(mapped ${WORK_DIR}/dllmap)
file(MAKE_DIRECTORY ${mapped})
file(COPY ${bin}/AcLight.dll ${bin}/AcLightTest.exe DESTINATION ${mapped})
set(dllmap "<configuration>\n  <dllmap dll=\"aclight\" target=\"${lib_dir}/libaclight.so.0\"/>\n</configuration>\n")
file(WRITE ${mapped}/AcLight.dll.config "${dllmap}")
file(WRITE ${mapped}/AcLightTest.exe.config "${dllmap}")
run(${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${env} ${MONO} --debug ${mapped}/AcLightTest.exe ${args})
string(STRIP "${RUN_OUTPUT}" out)
message(STATUS "through a dllmap:\n${out}")

# 3. The example of docs/c-api.md (the first csharp block of its C# section) compiles and runs.
file(READ ${DOC} doc)
string(FIND "${doc}" "## C# (" at)
string(SUBSTRING "${doc}" ${at} -1 doc)
string(FIND "${doc}" "```csharp\n" begin)
if(begin EQUAL -1)
  message(FATAL_ERROR "${DOC} has no csharp example in its C# section")
endif()
math(EXPR begin "${begin} + 10")
string(SUBSTRING "${doc}" ${begin} -1 doc)
string(FIND "${doc}" "```" end)
string(SUBSTRING "${doc}" 0 ${end} example)
file(WRITE ${WORK_DIR}/example/App.cs "${example}")
run(${MCS} ${mcs_flags} -r:${bin}/AcLight.dll -out:${bin}/App.exe ${WORK_DIR}/example/App.cs)
run(${CMAKE_COMMAND} -E env ${env} LD_LIBRARY_PATH=${lib_dir} ${MONO} --debug ${bin}/App.exe)
if(NOT RUN_OUTPUT MATCHES "320 UBO bytes")
  message(FATAL_ERROR "the docs/c-api.md example printed:\n${RUN_OUTPUT}")
endif()
string(STRIP "${RUN_OUTPUT}" out)
message(STATUS "the docs/c-api.md example:\n${out}")
