/*
 * neg_float.c — negative test object for tests/sh/target.sh: floating-point
 * arithmetic. Built for Cortex-M4F it must contain VFP instructions, built
 * for Cortex-M3 soft-float it must call __aeabi_* helpers; the scans that
 * guard the fixed-point ELF must flag both, or they prove nothing.
 */
float lm_neg_float(float a, float b);
double lm_neg_double(double a, double b);

float lm_neg_float(float a, float b)
{
    return a * b + 1.5f;
}

double lm_neg_double(double a, double b)
{
    return a / b;
}
