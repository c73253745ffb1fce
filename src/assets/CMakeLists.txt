# The asset records (docs/assets.md): one file per record type or algorithm.
file(GLOB ACLIGHT_ASSET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aclight PRIVATE ${ACLIGHT_ASSET_SOURCES})
# CUSTOM_RAW_JPEG textures decode through libjpeg(-turbo) (texture_jpeg.cpp).
find_package(JPEG REQUIRED)
target_link_libraries(aclight PRIVATE JPEG::JPEG)
