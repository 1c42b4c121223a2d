/*
 * semihost.c — the three semihosting calls the target programs use.
 */
#include "semihost.h"

#define SH_SYS_WRITE0 0x04u
#define SH_SYS_GET_CMDLINE 0x15u
#define SH_SYS_EXIT_EXTENDED 0x20u
#define SH_ADP_STOPPED_APPLICATION_EXIT 0x20026u

static uint32_t sh_call(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void sh_write0(const char *s)
{
    (void)sh_call(SH_SYS_WRITE0, s);
}

int sh_get_cmdline(char *buf, uint32_t size)
{
    uint32_t block[2];
    if (size < 2u) {
        return -1;
    }
    block[0] = (uint32_t)(uintptr_t)buf;
    block[1] = size - 1u;
    if (sh_call(SH_SYS_GET_CMDLINE, block) != 0u) {
        buf[0] = '\0';
        return -1;
    }
    buf[(block[1] < size - 1u) ? block[1] : (size - 1u)] = '\0';
    return 0;
}

void sh_exit(uint32_t code)
{
    static uint32_t block[2];
    block[0] = SH_ADP_STOPPED_APPLICATION_EXIT;
    block[1] = code;
    (void)sh_call(SH_SYS_EXIT_EXTENDED, block);
    /* not reached under qemu; on a debugger-less board, stop here */
    for (;;) {
        __asm__ volatile("" ::: "memory");
    }
}
