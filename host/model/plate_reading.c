/*
 * plate_reading.c — see plate_reading.h.
 */
#include "plate_reading.h"

double plate_reading_fz_n(double grf_zeroed_n)
{
    /* NaN stays NaN (a failed run is caught by its caller's finiteness check) */
    return grf_zeroed_n < 0.0 ? 0.0 : grf_zeroed_n;
}
