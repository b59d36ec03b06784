/* A full disk on demand, for the fault-injection tests (SafeOutputTest.cpp): preloaded with
 * LD_PRELOAD, it makes write(), pwrite(), writev(), fwrite(), fsync() and fdatasync() fail with
 * ENOSPC for every file under the folder named by PHASECAST_FAIL_WRITES_UNDER (an absolute path).
 * Other files (the terminal, pipes, other folders) are written as usual. With
 * PHASECAST_FAIL_SYNCS=0 only the writes fail, so that what a writer does not report itself
 * (libraries that ignore a failed write) must be caught by checking the file before the rename.
 * Mounting a tiny tmpfs would need privileges that CI containers do not grant. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static int underFailingFolder(int fd) {
    const char* folder = getenv("PHASECAST_FAIL_WRITES_UNDER");
    if (!folder || !*folder || fd < 0) return 0;
    char link[64], path[4096];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t n = readlink(link, path, sizeof path - 1);
    if (n <= 0) return 0;
    path[n] = '\0';
    const size_t len = strlen(folder);
    return strncmp(path, folder, len) == 0 && (path[len] == '/' || path[len] == '\0');
}

#define NEXT(name) ((__typeof__(&name))dlsym(RTLD_NEXT, #name))

ssize_t write(int fd, const void* buf, size_t count) {
    if (underFailingFolder(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return NEXT(write)(fd, buf, count);
}

ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
    if (underFailingFolder(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return NEXT(pwrite)(fd, buf, count, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t count, off_t offset) {
    if (underFailingFolder(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return NEXT(pwrite64)(fd, buf, count, offset);
}

ssize_t writev(int fd, const struct iovec* iov, int iovcnt) {
    if (underFailingFolder(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return NEXT(writev)(fd, iov, iovcnt);
}

size_t fwrite(const void* ptr, size_t size, size_t nmemb, FILE* stream) {
    if (underFailingFolder(fileno(stream))) {
        errno = ENOSPC;
        return 0;
    }
    return NEXT(fwrite)(ptr, size, nmemb, stream);
}

static int syncsFail(void) {
    const char* v = getenv("PHASECAST_FAIL_SYNCS");
    return !v || strcmp(v, "0") != 0;
}

int fsync(int fd) {
    if (syncsFail() && underFailingFolder(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return NEXT(fsync)(fd);
}

int fdatasync(int fd) {
    if (syncsFail() && underFailingFolder(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return NEXT(fdatasync)(fd);
}
