# cmake -P script behind the package_consumer test (tests/package/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/install_tree.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

# 1. Install into a fresh prefix.
aclight_install_tree(${ACLIGHT_BUILD_DIR} ${prefix})
foreach(f include/aclight/aclight.h include/aclight/lighting.hpp lib/libaclight.a
          lib/libaclight.so lib/cmake/aclight/aclightConfig.cmake lib/pkgconfig/aclight.pc
          bin/aclight)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install tree lacks ${f}")
  endif()
endforeach()
if(EXPECT_GL AND NOT EXISTS ${prefix}/lib/libaclight_gl.a)
  message(FATAL_ERROR "the install tree lacks lib/libaclight_gl.a")
endif()
run(${prefix}/bin/aclight version)

set(san_flags "")
set(san_link_flags "")
if(SANITIZE)
  set(san_flags "-fsanitize=${SANITIZE}")
  set(san_link_flags "-fsanitize=${SANITIZE}")
  # clang links the C++ half of UBSan's runtime only into C++ programs; a C program using the
  # instrumented C++ library needs it (and libstdc++) too.
  execute_process(COMMAND ${C_COMPILER} --version OUTPUT_VARIABLE compiler_version)
  if(compiler_version MATCHES "clang")
    string(APPEND san_link_flags " -fsanitize-link-c++-runtime -lstdc++")
  endif()
endif()
separate_arguments(san_link_list UNIX_COMMAND "${san_link_flags}")

# 2. CMake consumer: find_package(aclight) from the prefix only.
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/cmake-build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    "-DCMAKE_C_FLAGS=${san_flags}" "-DCMAKE_CXX_FLAGS=${san_flags}"
    "-DCMAKE_EXE_LINKER_FLAGS=${san_link_flags}" -DEXPECT_GL=${EXPECT_GL})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/cmake-build)
foreach(p consumer_cpp consumer_c_static consumer_c_shared)
  run(${WORK_DIR}/cmake-build/${p})
  message(STATUS "${p}: ${RUN_OUTPUT}")
endforeach()
if(EXPECT_GL)
  run(${WORK_DIR}/cmake-build/consumer_gl)
endif()

# 3. pkg-config consumer: the C program, against libaclight.so and (--static) libaclight.a.
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
set(ENV{PKG_CONFIG_LIBDIR} ${prefix}/lib/pkgconfig:/usr/lib/x86_64-linux-gnu/pkgconfig:/usr/lib/pkgconfig:/usr/share/pkgconfig)
run(${PKG_CONFIG} --cflags aclight)
string(STRIP "${RUN_OUTPUT}" cflags)
separate_arguments(cflags UNIX_COMMAND "${cflags}")
run(${PKG_CONFIG} --libs aclight)
string(STRIP "${RUN_OUTPUT}" libs)
separate_arguments(libs UNIX_COMMAND "${libs}")
run(${PKG_CONFIG} --static --libs aclight)
string(STRIP "${RUN_OUTPUT}" static_libs)
separate_arguments(static_libs UNIX_COMMAND "${static_libs}")
file(MAKE_DIRECTORY ${WORK_DIR}/pc)
run(${C_COMPILER} -std=c11 ${san_flags} ${cflags} -c ${CONSUMER_DIR}/consumer.c -o ${WORK_DIR}/pc/consumer.o)
run(${C_COMPILER} ${san_link_list} ${WORK_DIR}/pc/consumer.o ${libs} -Wl,-rpath,${prefix}/lib
    -o ${WORK_DIR}/pc/consumer_shared)
run(${WORK_DIR}/pc/consumer_shared)
message(STATUS "pkg-config shared: ${RUN_OUTPUT}")
# Static: ask the linker for the archive explicitly, since -laclight would pick the .so.
list(TRANSFORM static_libs REPLACE "^-laclight$" "-l:libaclight.a")
run(${C_COMPILER} ${san_link_list} ${WORK_DIR}/pc/consumer.o ${static_libs} -o ${WORK_DIR}/pc/consumer_static)
run(${WORK_DIR}/pc/consumer_static)
message(STATUS "pkg-config static: ${RUN_OUTPUT}")

# 3b. The C link lines of docs/c-api.md "Linking", which must be docs/install.md's, run as written:
# the consumer for app.c, this build's compiler for cc, its pkg-config, the prefix for /opt/aclight.
file(READ ${DOCS_DIR}/c-api.md capi_doc)
file(READ ${DOCS_DIR}/install.md install_doc)
string(REGEX MATCHALL "\ncc app\\.c [^\n]*" capi_lines "${capi_doc}")
string(REGEX MATCHALL "\ncc app\\.c [^\n]*" install_lines "${install_doc}")
list(LENGTH capi_lines n_lines)
if(NOT n_lines EQUAL 2 OR NOT capi_lines STREQUAL install_lines)
  message(FATAL_ERROR "docs/c-api.md and docs/install.md must give the same two `cc app.c` lines "
                      "(shared, static); c-api.md:${capi_lines}\ninstall.md:${install_lines}")
endif()
set(i 0)
foreach(line IN LISTS capi_lines)
  string(STRIP "${line}" line)
  math(EXPR i "${i} + 1")
  set(exe ${WORK_DIR}/pc/doc_line_${i})
  string(REGEX REPLACE "^cc app\\.c" "\"${C_COMPILER}\" \"${CONSUMER_DIR}/consumer.c\" -o \"${exe}\""
         cmd "${line}")
  string(REPLACE "pkg-config " "\"${PKG_CONFIG}\" " cmd "${cmd}")
  string(REPLACE "/opt/aclight" "${prefix}" cmd "${cmd}")
  run(sh -c "${cmd}")
  run(${exe})
  message(STATUS "docs line ${i} (${line}): ${RUN_OUTPUT}")
endforeach()

# 4. pkg-config consumer of the renderer (aclight-gl.pc), C++.
if(EXPECT_GL)
  run(${PKG_CONFIG} --cflags --libs aclight-gl)
  string(STRIP "${RUN_OUTPUT}" gl_flags)
  separate_arguments(gl_flags UNIX_COMMAND "${gl_flags}")
  run(${CXX_COMPILER} -std=c++20 ${san_flags} ${CONSUMER_DIR}/consumer_gl.cpp ${gl_flags}
      -Wl,-rpath,${prefix}/lib -o ${WORK_DIR}/pc/consumer_gl)
  run(${WORK_DIR}/pc/consumer_gl)
  message(STATUS "pkg-config gl: ${RUN_OUTPUT}")
endif()
