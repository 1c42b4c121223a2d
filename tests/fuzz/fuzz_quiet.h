/*
 * fuzz_quiet.h — for the fuzz targets whose code reports errors on stderr
 * (data files, specs, profiles): stderr goes to /dev/null while the code
 * runs, so that 300 s of inputs do not fill the disk with messages. A
 * crash inside is still caught (libFuzzer saves the input and exits non-
 * zero); rerun the saved input by hand to read the sanitizer's report.
 */
#ifndef FUZZ_QUIET_H
#define FUZZ_QUIET_H

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h> /* getenv */
#include <unistd.h>

static int fuzz_saved_stderr = -1;

static void fuzz_quiet_begin(void)
{
    int null_fd;
    if (getenv("FUZZ_VERBOSE") != NULL) {
        return;
    }
    fflush(stderr);
    null_fd = open("/dev/null", O_WRONLY);
    fuzz_saved_stderr = dup(2);
    dup2(null_fd, 2);
    close(null_fd);
}

static void fuzz_quiet_end(void)
{
    if (fuzz_saved_stderr < 0) {
        return;
    }
    fflush(stderr);
    dup2(fuzz_saved_stderr, 2);
    close(fuzz_saved_stderr);
    fuzz_saved_stderr = -1;
}

/* the input as a file (tmpfs when there is one): path in buf */
static const char *fuzz_write_file(const uint8_t *data, size_t size, const char *ext, char *buf, size_t buf_size)
{
    FILE *f;
    snprintf(buf, buf_size, "%s/fuzz_%d%s", access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp", (int)getpid(), ext);
    f = fopen(buf, "wb");
    if (f == NULL) {
        return NULL;
    }
    if (size > 0 && fwrite(data, 1, size, f) != size) {
        fclose(f);
        return NULL;
    }
    fclose(f);
    return buf;
}

#endif
