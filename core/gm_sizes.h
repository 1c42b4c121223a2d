/*
 * gm_sizes.h — the gymnast–mat model's compile-time sizes (gm_model.h
 * describes what each index is). Number-type free, so the harness's
 * double-valued descriptions (host/model/gm_spec.h) size their arrays with
 * the same constants as the core.
 */
#ifndef LM_GM_SIZES_H
#define LM_GM_SIZES_H

#define GM_NB 6 /* skeleton bodies */
#define GM_NQ (GM_NB + 2)
#define GM_NW 3 /* wobbling masses */
#define GM_NC 3 /* contact points */
#define GM_NJ 4 /* actuated joints: ankle, knee, hip, shoulder */
#define GM_NM (2 * GM_NJ) /* muscles / torque generators: ext + flex per joint */

#endif
