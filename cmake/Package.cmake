# Installable package (issue 6, docs/install.md): headers, the static libraries
# (aclight, aclight_gl), the shared library libaclight.so (the same objects as the static core,
# including the C API of include/aclight/aclight.h), the CLI, shaders, a CMake package
# (find_package(aclight) → aclight::aclight, aclight::aclight_shared, aclight::aclight_gl) and
# aclight.pc for pkg-config. Included once at the end of the top-level CMakeLists.txt, after every
# area has added its sources.
include(CMakePackageConfigHelpers)

# libaclight.so: every object of the static core, linked whole so nothing is dropped, with its
# own soname; its private dependencies (zlib, libpng, highway) become NEEDED entries.
add_library(aclight_shared SHARED ${PROJECT_SOURCE_DIR}/cmake/shared_library.cpp)
add_library(aclight::aclight_shared ALIAS aclight_shared)
set_target_properties(aclight_shared PROPERTIES OUTPUT_NAME aclight VERSION ${PROJECT_VERSION}
                                                SOVERSION ${PROJECT_VERSION_MAJOR}
                                                CXX_VISIBILITY_PRESET hidden)
target_include_directories(aclight_shared PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aclight_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,aclight>"
                                     PUBLIC Threads::Threads)

set(ACLIGHT_EXPORTED aclight aclight_shared)
set(ACLIGHT_HAVE_GL_TARGET OFF)
if(TARGET aclight_gl)
  list(APPEND ACLIGHT_EXPORTED aclight_gl)
  set(ACLIGHT_HAVE_GL_TARGET ON)
endif()

install(TARGETS ${ACLIGHT_EXPORTED} EXPORT aclightTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/aclight DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The C# wrapper (bindings/csharp/AcLight.cs, docs/c-api.md "C#"), a source file the user compiles.
install(FILES ${PROJECT_SOURCE_DIR}/bindings/csharp/AcLight.cs DESTINATION ${CMAKE_INSTALL_DATADIR}/aclight/csharp)
if(EXISTS ${PROJECT_SOURCE_DIR}/shaders)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aclight/shaders)
endif()

# aclight_gl's link-only dependencies (src/gpu/CMakeLists.txt), recreated in the consumer.
set(ACLIGHT_CONFIG_GL_DEPENDENCIES "")
if(ACLIGHT_HAVE_GL_TARGET)
  set(ACLIGHT_CONFIG_GL_DEPENDENCIES [=[
find_dependency(OpenGL COMPONENTS EGL OpenGL)
find_dependency(PkgConfig)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)]=])
endif()
set(ACLIGHT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aclight)
install(EXPORT aclightTargets NAMESPACE aclight:: DESTINATION ${ACLIGHT_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/aclightConfig.cmake.in
  ${PROJECT_BINARY_DIR}/aclightConfig.cmake INSTALL_DESTINATION ${ACLIGHT_CMAKE_DIR})
# 0.x: minor versions are not compatible with each other.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/aclightConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/aclightConfig.cmake ${PROJECT_BINARY_DIR}/aclightConfigVersion.cmake
  DESTINATION ${ACLIGHT_CMAKE_DIR})

# pkg-config: relocatable (prefix from the .pc file's own place), since `cmake --install --prefix`
# may install somewhere other than CMAKE_INSTALL_PREFIX.
string(REGEX REPLACE "[^/]+" ".." ACLIGHT_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(${PROJECT_SOURCE_DIR}/cmake/aclight.pc.in ${PROJECT_BINARY_DIR}/aclight.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/aclight.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(ACLIGHT_HAVE_GL_TARGET)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/aclight-gl.pc.in ${PROJECT_BINARY_DIR}/aclight-gl.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/aclight-gl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
