# Calendar and sky evaluation (docs/sky.md): GameTime, SkyDesc, GameSky and LScape's relight.
target_sources(aclight PRIVATE
  calendar.cpp
  day_group.cpp
  bracket.cpp
  lighting_lerp.cpp
  fog.cpp
  fog_factor.cpp
  sky_objects.cpp
  snapshot.cpp
  snapshot_settings.cpp
  environs.cpp
  sky_clock.cpp)
