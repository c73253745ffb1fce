#include <gtest/gtest.h>

#include "aclight/region.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(SkyKeyframe, ConvertTimeOfDay_ExposesAmbBrightScalar) {
  SkyTimeOfDay tod;
  tod.begin = 0.25f;
  tod.dir_bright = 0.5f;
  tod.dir_heading = 90.0f;
  tod.dir_pitch = 30.0f;
  tod.dir_color = 0xFFDCDCDCu;
  tod.amb_bright = 0.4f;
  tod.amb_color = 0xFFC864FFu;  // r 200, g 100, b 255
  tod.min_world_fog = 10.0f;
  tod.max_world_fog = 400.0f;
  tod.world_fog_color = 0xFF171728u;
  tod.world_fog = 1;
  SkyKeyframe k = convert_time_of_day(tod);
  // The scalar is exposed as it is in the record, not folded into the colour.
  EXPECT_EQ(k.amb_bright, 0.4f);
  EXPECT_EQ(k.dir_bright, 0.5f);
  // Raw colours are the record's bytes, not pre-multiplied.
  EXPECT_EQ(k.amb_color_raw, (Color8{200, 100, 255, 255}));
  EXPECT_EQ(k.dir_color_raw, (Color8{220, 220, 220, 255}));
  // ambient_color = amb_color_raw * amb_bright, with the byte scaled by float(1/255):
  // python3: struct f32 of 200*f32(1/255) = 0.78431374, *0.4 -> f32 0.3137255
  //          100 -> 0.39215687 * 0.4 = 0.15686275; 255 -> 1.0 * 0.4 = 0.4
  EXPECT_FLOAT_EQ(k.ambient_color.x, 0.3137255f);
  EXPECT_FLOAT_EQ(k.ambient_color.y, 0.15686275f);
  EXPECT_FLOAT_EQ(k.ambient_color.z, 0.4f);
  EXPECT_EQ(k.ambient_color.x, 200.0f * kByteToFloat * 0.4f);
  // sun_color = 220/255 * 0.5 = 0.43137255
  EXPECT_FLOAT_EQ(k.sun_color.x, 0.43137255f);
  EXPECT_EQ(k.world_fog_color, (Color8{0x17, 0x17, 0x28, 0xFF}));
  EXPECT_TRUE(k.world_fog);
  EXPECT_EQ(k.max_world_fog, 400.0f);
  EXPECT_EQ(k.dir_heading, 90.0f);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
