# Calendar and sky evaluation (spec retail-behaviour §1–§3, §6; issue 4).
target_sources(aclight PRIVATE
  calendar.cpp
  day_group.cpp
  bracket.cpp
  lighting_lerp.cpp
  fog.cpp
  sky_objects.cpp
  snapshot.cpp
  environs.cpp
  sky_clock.cpp)
