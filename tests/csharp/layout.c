/* Prints the C layout of the structs the C# binding marshals (tests/csharp): one line
 * "<C# type> <C# field> <offset>" per field and "<C# type> * <size>" per struct, from the
 * installed header. AcLightTest.exe compares each with Marshal.OffsetOf / Marshal.SizeOf.
 * ACLIGHT_TEST_STATIC_LIGHTS: the header declares aclight_static_light (the runner detects it). */
#include <stddef.h>
#include <stdio.h>

#include "aclight/aclight.h"

#define FIELD(type, cs_type, field, cs_field) \
  printf("%s %s %zu\n", cs_type, cs_field, offsetof(type, field))
#define SIZE(type, cs_type) printf("%s * %zu\n", cs_type, sizeof(type))

int main(void) {
  SIZE(aclight_lighting, "Lighting");
  FIELD(aclight_lighting, "Lighting", ambient_level, "AmbientLevel");
  FIELD(aclight_lighting, "Lighting", ambient_color, "AmbientColor");
  FIELD(aclight_lighting, "Lighting", sun, "Sun");
  FIELD(aclight_lighting, "Lighting", sun_color, "SunColor");
  FIELD(aclight_lighting, "Lighting", fog_enabled, "FogEnabled");
  FIELD(aclight_lighting, "Lighting", fog_min, "FogMin");
  FIELD(aclight_lighting, "Lighting", fog_max, "FogMax");
  FIELD(aclight_lighting, "Lighting", fog_color, "FogColor");
  FIELD(aclight_lighting, "Lighting", day_group, "DayGroup");
  FIELD(aclight_lighting, "Lighting", t, "T");
  /* The element types: uint8_t[3] and float[3]. */
  printf("Rgb8 * %zu\n", sizeof(((aclight_lighting*)0)->ambient_color));
  printf("Vec3 * %zu\n", sizeof(((aclight_lighting*)0)->sun));
  /* The enums the binding passes as C# enums (int). */
  printf("Model * %zu\n", sizeof(aclight_model));
  printf("UboLayout * %zu\n", sizeof(aclight_ubo_layout));
  SIZE(aclight_calendar, "CalendarTime");
  FIELD(aclight_calendar, "CalendarTime", time, "Time");
  FIELD(aclight_calendar, "CalendarTime", time_of_day_begin, "TimeOfDayBegin");
  FIELD(aclight_calendar, "CalendarTime", year, "Year");
  FIELD(aclight_calendar, "CalendarTime", day, "Day");
  FIELD(aclight_calendar, "CalendarTime", season, "Season");
  FIELD(aclight_calendar, "CalendarTime", hour, "Hour");
  FIELD(aclight_calendar, "CalendarTime", is_night, "IsNight");
  FIELD(aclight_calendar, "CalendarTime", day_group, "DayGroup");
  FIELD(aclight_calendar, "CalendarTime", t, "T");
  SIZE(aclight_sky_object, "SkyObject");
  FIELD(aclight_sky_object, "SkyObject", gfx_id, "GfxId");
  FIELD(aclight_sky_object, "SkyObject", pes_id, "PesId");
  FIELD(aclight_sky_object, "SkyObject", heading, "Heading");
  FIELD(aclight_sky_object, "SkyObject", rotation, "Rotation");
  FIELD(aclight_sky_object, "SkyObject", tex_velocity, "TexVelocityX");
  printf("SkyObject TexVelocityY %zu\n",
         offsetof(aclight_sky_object, tex_velocity) + sizeof(float));
  FIELD(aclight_sky_object, "SkyObject", transparent, "Transparent");
  FIELD(aclight_sky_object, "SkyObject", luminosity, "Luminosity");
  FIELD(aclight_sky_object, "SkyObject", max_bright, "MaxBright");
  FIELD(aclight_sky_object, "SkyObject", properties, "Properties");
  SIZE(aclight_object_ambient, "ObjectAmbient");
  FIELD(aclight_object_ambient, "ObjectAmbient", intensity, "Intensity");
  FIELD(aclight_object_ambient, "ObjectAmbient", color, "Color");
  SIZE(aclight_sky_settings, "SkySettings");
  FIELD(aclight_sky_settings, "SkySettings", environs, "Environs");
  FIELD(aclight_sky_settings, "SkySettings", always_daylight, "AlwaysDaylight");
  FIELD(aclight_sky_settings, "SkySettings", enclosed_cell, "EnclosedCell");
#ifdef ACLIGHT_TEST_STATIC_LIGHTS
  SIZE(aclight_static_light, "StaticLight");
  FIELD(aclight_static_light, "StaticLight", type, "Type");
  FIELD(aclight_static_light, "StaticLight", position, "Position");
  FIELD(aclight_static_light, "StaticLight", direction, "Direction");
  FIELD(aclight_static_light, "StaticLight", color, "Color");
  FIELD(aclight_static_light, "StaticLight", intensity, "Intensity");
  FIELD(aclight_static_light, "StaticLight", falloff, "Falloff");
  FIELD(aclight_static_light, "StaticLight", cone_angle, "ConeAngle");
#endif
  return 0;
}
