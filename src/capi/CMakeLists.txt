# The C API (include/aclight/aclight.h, docs/c-api.md): compiled into the core, so libaclight.a
# and libaclight.so both carry it.
target_sources(aclight PRIVATE capi_common.cpp capi_sky.cpp capi_light.cpp capi_clock.cpp capi_ubo.cpp
  capi_interior.cpp capi_calendar.cpp capi_sky_state.cpp)

# The header's version macros must say what the project is.
file(STRINGS ${PROJECT_SOURCE_DIR}/include/aclight/aclight.h _aclight_h_version
     REGEX "^#define ACLIGHT_VERSION_(MAJOR|MINOR|PATCH) ")
string(REGEX REPLACE "[^0-9;]*([0-9]+)" "\\1" _aclight_h_version "${_aclight_h_version}")
list(JOIN _aclight_h_version "." _aclight_h_version)
if(NOT _aclight_h_version VERSION_EQUAL PROJECT_VERSION)
  message(FATAL_ERROR "include/aclight/aclight.h says version ${_aclight_h_version}, "
                      "the project is ${PROJECT_VERSION}: update ACLIGHT_VERSION_*")
endif()
