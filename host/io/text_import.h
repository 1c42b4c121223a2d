/*
 * text_import.h — force-plate data as text (import.h): OpenSim .mot/.sto
 * external loads, or plain columns of vertical force in N.
 *
 * Layout: an optional OpenSim header (lines up to `endheader`), a line of
 * column names (optional for plain columns: a first line of numbers is
 * data), then one row per sample. Fields separated by tabs, commas or
 * blanks (the first line decides), CR LF or LF line ends, blank lines
 * ignored. Numbers are read strictly (host/model/numtext.h); every bad
 * field is reported as file:line:column (the first 20 printed, all
 * counted) and the import fails: a row is never dropped or guessed.
 *
 * Columns: `time` (or t, time_s) gives the rate (uniform within 0.1 %, or
 * an error at the first row that is not); OpenSim's [P]ground_force_vx ..
 * [P]ground_torque_z, grouped by the prefix P ("", "1_", "r_", ...) into
 * plates (forces in N in OpenSim's ground frame, y up; centre of pressure
 * in m; torque in N·m about it); otherwise every column is the vertical
 * force of one plate in N (the --rate must then be given without a time
 * column).
 */
#ifndef LM_IO_TEXT_IMPORT_H
#define LM_IO_TEXT_IMPORT_H

#include <stddef.h>

#include "import.h"
#include "recording.h"

int io_text_import(const char *path, const io_import_opts *o, io_recording *r, char *err, size_t err_size);

#endif
