aclight_add_test(test_landtex landtex_choice_test.cpp landtex_merge_test.cpp
                 land_surf_cache_test.cpp terrain_images_test.cpp)
