# The whole-dat check (docs/check.md): one record's check, and the walk over a dat.
target_sources(aclight PRIVATE record_check.cpp texture_check.cpp dat_check.cpp issue.cpp)
