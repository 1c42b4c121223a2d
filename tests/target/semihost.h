/*
 * semihost.h — ARM semihosting without newlib: `bkpt 0xab`, r0 = operation,
 * r1 = argument block. qemu must run with
 * `-semihosting-config enable=on,target=native,...` (without it the bkpt
 * faults and qemu aborts with status 134; it does not hang).
 */
#ifndef LM_SEMIHOST_H
#define LM_SEMIHOST_H

#include <stdint.h>

/* Print a NUL-terminated string on the semihosting console (SYS_WRITE0). */
void sh_write0(const char *s);
/* Copy the command line (`-semihosting-config ...,arg=A,arg=B` → "A B")
 * into buf (NUL-terminated). Returns 0 on success, -1 if unavailable. */
int sh_get_cmdline(char *buf, uint32_t size);
/* Stop the simulation with an exit code (SYS_EXIT_EXTENDED,
 * ADP_Stopped_ApplicationExit): qemu exits with status code & 255. */
void sh_exit(uint32_t code) __attribute__((noreturn));

#endif
