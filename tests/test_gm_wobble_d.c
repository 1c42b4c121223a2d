/* test_gm_wobble_d.c — the wobbling-mass element, double build (see the .inc). */
#define LM_REAL_DOUBLE 1
#include "test_gm_wobble_body.inc"

int main(void)
{
    run("double");
    return test_summary("test_gm_wobble_d");
}
