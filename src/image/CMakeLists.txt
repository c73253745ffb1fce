# Image files and comparisons (aclight diff): PNG I/O through libpng, sRGB → CIELAB, ΔE2000.
target_sources(aclight PRIVATE png_io.cpp srgb_to_lab.cpp delta_e2000.cpp image_diff.cpp)
target_link_libraries(aclight PRIVATE PNG::PNG)
