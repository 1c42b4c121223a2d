/*
 * startup.c — freestanding Cortex-M start-up for the target test programs:
 * the vector table, the reset handler (copy .data, zero .bss, paint the
 * stack, call main, exit through semihosting), fault handlers that report
 * and exit, and the four mem* functions GCC may emit calls to even in
 * freestanding code (struct copies and initialisations). No newlib.
 *
 * GCC 12 at -O2 recognises copy/zero loops and replaces them with calls to
 * memcpy/memset — here that would be infinite recursion inside memcpy
 * itself, or a call before .data exists. Every such loop is compiled with
 * loop-pattern distribution off (LM_NO_LIBCALL), on top of -ffreestanding.
 *
 * The FPU is left disabled (CPACR untouched) in the fixed-point build: any
 * floating-point instruction that slipped in would raise a UsageFault (NOCP)
 * and end the run with status 3 — a run-time backstop for the ELF scan
 * in tests/sh/target.sh. Define LM_TARGET_FPU to enable it.
 */
#include <stddef.h>
#include <stdint.h>

#include "fmt.h"
#include "semihost.h"
#include "target.h"

#define LM_NO_LIBCALL __attribute__((optimize("no-tree-loop-distribute-patterns")))

extern uint32_t _sidata[];
extern uint32_t _sdata[];
extern uint32_t _edata[];
extern uint32_t _sbss[];
extern uint32_t _ebss[];
extern uint32_t _sstack[];
extern uint32_t _estack[];

int main(void);

void lm_reset_handler(void) __attribute__((noreturn));
void lm_fault_handler(void) __attribute__((noreturn));
void lm_unexpected_handler(void) __attribute__((noreturn));

#define LM_STACK_PAINT 0x5AC3A55Cu
/* bytes below the reset handler's frame that are not painted */
#define LM_STACK_PAINT_MARGIN 64u

typedef void (*lm_vector)(void);

/* Cortex-M exception vectors 0..15; the external interrupts are unused. */
__attribute__((section(".vectors"), used)) static const lm_vector lm_vectors[16] = {
    (lm_vector)(uintptr_t)_estack, /* initial SP (a data address in a code table) */
    lm_reset_handler,
    lm_fault_handler,      /* NMI */
    lm_fault_handler,      /* HardFault */
    lm_fault_handler,      /* MemManage */
    lm_fault_handler,      /* BusFault */
    lm_fault_handler,      /* UsageFault */
    0, 0, 0, 0,            /* reserved */
    lm_unexpected_handler, /* SVCall */
    lm_unexpected_handler, /* DebugMonitor */
    0,                     /* reserved */
    lm_unexpected_handler, /* PendSV */
    lm_unexpected_handler, /* SysTick */
};

/* the 32-bit words from lo up to hi, two linker symbols (or a symbol and
 * an address in its region), by their addresses: comparing pointers to
 * different objects, as a C loop over them would, is undefined in C */
static uint32_t lm_words(const void *lo, const void *hi)
{
    uintptr_t a = (uintptr_t)lo;
    uintptr_t b = (uintptr_t)hi;
    return (b > a) ? (uint32_t)((b - a) / 4u) : 0u;
}

LM_NO_LIBCALL void lm_reset_handler(void)
{
    uint32_t *sp_now = (uint32_t *)__builtin_frame_address(0);
    uint32_t n;
    uint32_t i;
    int status;
    /* bounded by the linker's section sizes */
    n = lm_words(_sdata, _edata);
    for (i = 0u; i < n; ++i) {
        _sdata[i] = _sidata[i];
    }
    n = lm_words(_sbss, _ebss);
    for (i = 0u; i < n; ++i) {
        _sbss[i] = 0u;
    }
#if defined(LM_TARGET_FPU)
    /* CPACR: full access to CP10 and CP11 */
    *(volatile uint32_t *)0xE000ED88u |= (0xFu << 20);
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    /* paint the stack below this frame for the high-water mark */
    n = lm_words(_sstack, sp_now);
    n = (n > (LM_STACK_PAINT_MARGIN / 4u)) ? (n - (LM_STACK_PAINT_MARGIN / 4u)) : 0u;
    for (i = 0u; i < n; ++i) {
        ((volatile uint32_t *)_sstack)[i] = LM_STACK_PAINT;
    }
    status = main();
    sh_exit((uint32_t)status);
}

uint32_t lm_stack_size(void)
{
    return (uint32_t)((uintptr_t)_estack - (uintptr_t)_sstack);
}

uint32_t lm_stack_used(void)
{
    const volatile uint32_t *p = _sstack;
    uint32_t n = lm_words(_sstack, _estack);
    uint32_t i = 0u;
    while ((i < n) && (p[i] == LM_STACK_PAINT)) {
        ++i;
    }
    return (n - i) * 4u;
}

static void lm_report_and_exit(const char *what, uint32_t code) __attribute__((noreturn));
static void lm_report_and_exit(const char *what, uint32_t code)
{
    char line[96];
    lm_fmt f;
    /* ICSR.VECTACTIVE says which exception we are in; CFSR/HFSR why */
    uint32_t icsr = *(volatile uint32_t *)0xE000ED04u;
    uint32_t cfsr = *(volatile uint32_t *)0xE000ED28u;
    uint32_t hfsr = *(volatile uint32_t *)0xE000ED2Cu;
    lm_fmt_init(&f, line, sizeof line);
    lm_fmt_str(&f, what);
    lm_fmt_str(&f, ": exception ");
    lm_fmt_u64(&f, icsr & 0x1FFu);
    lm_fmt_str(&f, " CFSR ");
    lm_fmt_hex(&f, cfsr, 8u);
    lm_fmt_str(&f, " HFSR ");
    lm_fmt_hex(&f, hfsr, 8u);
    lm_fmt_char(&f, '\n');
    sh_write0(line);
    sh_exit(code);
}

void lm_fault_handler(void)
{
    lm_report_and_exit("FAULT", LM_EXIT_FAULT);
}

void lm_unexpected_handler(void)
{
    lm_report_and_exit("UNEXPECTED EXCEPTION", LM_EXIT_FAULT);
}

/* ---- what GCC may call even with -ffreestanding -------------------------- */

void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memmove(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);
int memcmp(const void *a, const void *b, size_t n);

LM_NO_LIBCALL void *memcpy(void *restrict dst, const void *restrict src, size_t n)
{
    unsigned char *d = (unsigned char *)dst;
    const unsigned char *s = (const unsigned char *)src;
    size_t i;
    for (i = 0u; i < n; ++i) {
        d[i] = s[i];
    }
    return dst;
}

LM_NO_LIBCALL void *memmove(void *dst, const void *src, size_t n)
{
    unsigned char *d = (unsigned char *)dst;
    const unsigned char *s = (const unsigned char *)src;
    size_t i;
    if ((uintptr_t)d < (uintptr_t)s) {
        for (i = 0u; i < n; ++i) {
            d[i] = s[i];
        }
    } else {
        for (i = n; i > 0u; --i) {
            d[i - 1u] = s[i - 1u];
        }
    }
    return dst;
}

/* a word at a time between the unaligned ends, as a libc's memset is: the
 * core's one zeroed local (gm_body.c origin_acc, 112 bytes) costs the step
 * about 1.2k instructions byte by byte and about 0.3k so (issue 14, eighth
 * pass; core/README.md). may_alias: the words are stored over objects of
 * any type. */
typedef uint32_t __attribute__((may_alias)) lm_word;

LM_NO_LIBCALL void *memset(void *dst, int c, size_t n)
{
    unsigned char *d = (unsigned char *)dst;
    const unsigned char b = (unsigned char)c;
    const uint32_t w = (uint32_t)b * 0x01010101u;
    size_t left = n;
    lm_word *dw;
    while ((left > 0u) && (((uintptr_t)d & 3u) != 0u)) {
        *d++ = b;
        --left;
    }
    dw = (lm_word *)(void *)d;
    for (; left >= 4u; left -= 4u) {
        *dw++ = w;
    }
    d = (unsigned char *)dw;
    while (left > 0u) {
        *d++ = b;
        --left;
    }
    return dst;
}

LM_NO_LIBCALL int memcmp(const void *a, const void *b, size_t n)
{
    const unsigned char *x = (const unsigned char *)a;
    const unsigned char *y = (const unsigned char *)b;
    size_t i;
    for (i = 0u; i < n; ++i) {
        if (x[i] != y[i]) {
            return (x[i] < y[i]) ? -1 : 1;
        }
    }
    return 0;
}
