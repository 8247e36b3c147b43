#pragma once

#include <QtTest>

// Built with AddressSanitizer (tools/sanitize.sh, the fuzz targets' build)? The one place the tests ask.
#if defined(__SANITIZE_ADDRESS__)
#define FP_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FP_UNDER_ASAN 1
#endif
#endif
#ifndef FP_UNDER_ASAN
#define FP_UNDER_ASAN 0
#endif

// A test that plans poor paths (a schedule of up to 24 rounds of stops) takes about a minute under the sanitizers
// and 2 s in Release; the same schedule code runs under the sanitizers in tst_flight's turning-leg and corner tests.
// tools/test.sh runs it in Release first, and the sanitizer run reports it as skipped, with why.
#define SKIP_UNDER_SANITIZERS(why)                                                                     \
    do {                                                                                               \
        if (FP_UNDER_ASAN) QSKIP("run in Release only (tools/test.sh's first ctest): " why);           \
    } while (0)
