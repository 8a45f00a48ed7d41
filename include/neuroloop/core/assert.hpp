#pragma once
// Internal invariants: checked in sanitizer and debug builds, free in Release.
#include <cstdio>
#include <cstdlib>

#if defined(NEUROLOOP_ASSERTIONS) || !defined(NDEBUG)
#define NEUROLOOP_ASSERT(cond)                                                                  \
    do {                                                                                        \
        if (!(cond)) {                                                                          \
            std::fprintf(stderr, "%s:%d: internal error: assertion '%s' failed\n", __FILE__, __LINE__, #cond); \
            std::abort();                                                                       \
        }                                                                                       \
    } while (0)
#else
#define NEUROLOOP_ASSERT(cond) ((void)0)
#endif
