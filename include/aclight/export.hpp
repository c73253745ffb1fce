// ACLIGHT_API marks what the library exports. The library is built with hidden visibility, so
// only functions and classes marked here are part of libaclight.so's interface (the C API and the
// documented C++ API); internal helpers stay private to the library.
#pragma once

// aclight.h defines the same macro for C; whichever comes first defines it.
#ifndef ACLIGHT_API
#if defined(_WIN32)
#define ACLIGHT_API
#else
#define ACLIGHT_API __attribute__((visibility("default")))
#endif
#endif
