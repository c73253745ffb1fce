aclight_add_test(test_records region_test.cpp terrain_desc_test.cpp landblock_test.cpp
                 sky_keyframe_test.cpp)
