# A project that uses an installed aclight (the package_consumer test builds it).
cmake_minimum_required(VERSION 3.25)
project(aclight_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_C_STANDARD 11)
option(EXPECT_GL "aclight::aclight_gl must exist" OFF)

find_package(aclight 0.1 REQUIRED CONFIG)

add_executable(consumer_cpp consumer.cpp)
target_link_libraries(consumer_cpp PRIVATE aclight::aclight)

# The same C program against the static and the shared library.
add_executable(consumer_c_static consumer.c)
target_link_libraries(consumer_c_static PRIVATE aclight::aclight)
add_executable(consumer_c_shared consumer.c)
target_link_libraries(consumer_c_shared PRIVATE aclight::aclight_shared)

if(EXPECT_GL)
  if(NOT TARGET aclight::aclight_gl)
    message(FATAL_ERROR "find_package(aclight) did not give aclight::aclight_gl")
  endif()
  add_executable(consumer_gl consumer_gl.cpp)
  target_link_libraries(consumer_gl PRIVATE aclight::aclight_gl)
endif()
