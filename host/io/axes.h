/*
 * axes.h — from a file's frame to the rig bus's (docs/RIG-BUS.md: x
 * medio-lateral, y antero-posterior = the gymnast's facing direction,
 * z vertical up): a rotation given by two of the file's axes, the one
 * that points forward and the one that points up. x is forward × up, so
 * the bus frame is right-handed whatever the file's was; forces and
 * moments turn the same way (a rotation keeps both).
 */
#ifndef LM_IO_AXES_H
#define LM_IO_AXES_H

typedef struct io_axes {
    int forward;  /* the file's axis pointing forward: +1/-1 x, +2/-2 y, +3/-3 z */
    int up;       /* the file's vertical axis, pointing up */
} io_axes;

/* "+x", "-y", "z" (= "+z") ...: returns the code, or 0 if s is none of them. */
int io_axis_parse(const char *s);
/* the code's name ("+x") */
const char *io_axis_name(int code);

/* 0 if forward and up are valid and distinct axes, else -1. */
int io_axes_check(const io_axes *a);

/* out (bus frame) = the rotation applied to in (the file's frame). */
void io_axes_apply(const io_axes *a, const double in[3], double out[3]);

#endif
