/* Holds back the reading of one file, for the viewer's progressive-load test
 * (ProgressiveViewerTest.cpp): preloaded with LD_PRELOAD, fread() of the file named by
 * PHASECAST_GATE_FILE (an absolute path, links resolved) hands out only its first
 * PHASECAST_GATE_BYTES bytes until a file named by PHASECAST_GATE_OPEN exists (polled every 5 ms,
 * at most 60 s, after which it reads on, so that a broken test ends). The test opens the gate
 * when the viewer has said what it drew, so the order of events is fixed, not a race with the
 * inflate. Other files and other calls are left alone. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define NEXT(name) ((__typeof__(&name))dlsym(RTLD_NEXT, #name))

static int isGatedFile(FILE* f) {
    const char* gated = getenv("PHASECAST_GATE_FILE");
    if (!gated || !*gated || !f) return 0;
    char link[64], path[PATH_MAX];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fileno(f));
    const ssize_t n = readlink(link, path, sizeof path - 1);
    if (n <= 0) return 0;
    path[n] = '\0';
    return strcmp(path, gated) == 0;
}

static int gateOpen(void) {
    const char* open = getenv("PHASECAST_GATE_OPEN");
    return !open || access(open, F_OK) == 0;
}

size_t fread(void* ptr, size_t size, size_t count, FILE* f) {
    if (size != 1 || !isGatedFile(f)) return NEXT(fread)(ptr, size, count, f);
    const long limit = atol(getenv("PHASECAST_GATE_BYTES") ? getenv("PHASECAST_GATE_BYTES") : "0");
    const long at = ftell(f);
    if (!gateOpen() && at >= 0 && at + (long)count > limit) {
        if (at < limit) return NEXT(fread)(ptr, 1, (size_t)(limit - at), f);  /* up to the gate */
        const struct timespec tick = {0, 5000000};
        for (int i = 0; i < 12000 && !gateOpen(); ++i) nanosleep(&tick, NULL);
    }
    return NEXT(fread)(ptr, 1, count, f);
}
