/* test_gm_wobble_q.c — the wobbling-mass element, fixed-point build (see the .inc). */
#include "test_gm_wobble_body.inc"

int main(void)
{
    run("fixed");
    return test_summary("test_gm_wobble_q");
}
