/*
 * main.c — the target test program: runs the registered scenarios entirely
 * inside the core, prints one result line per scenario (the same line the
 * host runner prints, see run.h) and the stack high-water mark, and exits
 * through semihosting with a status from target.h.
 *
 * Command line (semihosting, `-semihosting-config ...,arg=PROG,arg=NAME`):
 * with a scenario NAME only that one runs; otherwise all of them.
 */
#include "fmt.h"
#include "run.h"
#include "semihost.h"
#include "target.h"

#define LM_MAX_SCENARIOS 64u

/* start-up probes: .data must have been copied and .bss zeroed */
static volatile uint32_t lm_data_probe = 0x1234ABCDu;
static volatile uint32_t lm_bss_probe;

void *memset(void *dst, int c, size_t n); /* startup.c: the core's one libc call */

/* start-up probe of startup.c's memset, which works a word at a time: every
 * start (0-3 bytes off a word) and length 0-17 sets exactly its bytes. The
 * core's one use of it (gm_body.c origin_acc) is overwritten before it is
 * read, so the trace hashes would not see a wrong memset: this does. */
static int memset_works(void)
{
    static unsigned char buf[24];
    uint32_t off;
    uint32_t len;
    uint32_t i;
    for (off = 0u; off < 4u; ++off) {
        for (len = 0u; len < 18u; ++len) {
            for (i = 0u; i < sizeof buf; ++i) {
                buf[i] = 0xA5u;
            }
            if (memset(&buf[off], 0x3C, len) != &buf[off]) {
                return 0;
            }
            for (i = 0u; i < sizeof buf; ++i) {
                unsigned char want = ((i >= off) && (i < off + len)) ? 0x3Cu : 0xA5u;
                if (buf[i] != want) {
                    return 0;
                }
            }
        }
    }
    return 1;
}

/* the second space-separated word of the command line, or "" */
static const char *first_arg(char *cmd, uint32_t size)
{
    uint32_t i;
    uint32_t start = size;
    for (i = 0u; (i < size) && (cmd[i] != '\0'); ++i) {
        if (cmd[i] == ' ') {
            if (start == size) {
                start = i + 1u;
            } else {
                cmd[i] = '\0';
                break;
            }
        }
    }
    return (start < size) ? &cmd[start] : "";
}

static uint32_t run_one(const lm_scenario *s)
{
    static lm_run_result r;
    static char line[160];
    lm_run(s, &r);
    int whole = lm_format_result(line, sizeof line, s, &r);
    sh_write0(line);
    return whole ? LM_EXIT_OK : LM_EXIT_OUTPUT;
}

int main(void)
{
    static char cmd[128];
    static char line[96];
    const char *name = "";
    uint32_t status = LM_EXIT_OK;
    lm_fmt f;
    if ((lm_data_probe != 0x1234ABCDu) || (lm_bss_probe != 0u)) {
        sh_write0("start-up failed: .data not copied or .bss not zeroed\n");
        return (int)LM_EXIT_STARTUP;
    }
    if (!memset_works()) {
        sh_write0("start-up failed: memset wrong\n");
        return (int)LM_EXIT_STARTUP;
    }
    if (sh_get_cmdline(cmd, sizeof cmd) == 0) {
        name = first_arg(cmd, sizeof cmd);
    }
    if (name[0] != '\0') {
        const lm_scenario *s = lm_find_scenario(name);
        if (s == 0) {
            sh_write0("unknown scenario\n");
            return (int)LM_EXIT_USAGE;
        }
        status = run_one(s);
    } else {
        uint32_t i;
        for (i = 0u; (i < LM_MAX_SCENARIOS) && (lm_scenarios[i] != 0); ++i) {
            uint32_t st = run_one(lm_scenarios[i]);
            if (st != LM_EXIT_OK) {
                status = st;
            }
        }
    }
    lm_fmt_init(&f, line, sizeof line);
    lm_fmt_str(&f, "stack_used ");
    lm_fmt_u64(&f, lm_stack_used());
    lm_fmt_str(&f, " of ");
    lm_fmt_u64(&f, lm_stack_size());
    lm_fmt_str(&f, " bytes\n");
    sh_write0(line);
    return (int)status;
}
