/* test_guarded_d.c — the guarded bodies' tests (test_guarded.c) in the
 * double build: the same states, the guarded forms against the checked
 * ones, all of gm_data equal bit for bit. */
#define LM_REAL_DOUBLE 1
#include "test_guarded.c"
