/*
 * ini.h — the project's data-file format and its checked reader.
 *
 * Format (one dependency-free text format for every parameter set and
 * thesis table in data/):
 *     # comment line
 *     [section.name]
 *     key_with_unit_m = 0.442        ; Table 4.2 (thigh length)
 * Every `key = value` line must end with `; <source>` naming the thesis
 * table/section (or "estimate: why") the value comes from — a value with no
 * source is an error. Keys carry their unit (`_m`, `_kg`, `_n_per_m`, …).
 *
 * Errors are reported as `file:line: error: what` and counted; the reader
 * keeps going so one run lists every problem. Typed getters check
 * presence, number syntax, finiteness and range; ini_report_unused flags
 * keys nobody asked for (misspellings, unknown parameters); duplicates of a
 * key within a section, or of a section, are errors at load time.
 */
#ifndef LM_MODEL_INI_H
#define LM_MODEL_INI_H

#include <stddef.h>

#include "ini_index.h"

#define INI_NAME_MAX 96
#define INI_VALUE_MAX 256

typedef struct ini_entry {
    char section[INI_NAME_MAX];
    char key[INI_NAME_MAX];
    char value[INI_VALUE_MAX];
    char source[INI_VALUE_MAX];
    int line;
    int used;
} ini_entry;

typedef struct ini_section {
    char name[INI_NAME_MAX];
    int line;
} ini_section;

typedef struct ini_doc {
    char path[256];
    ini_entry *entries;
    int n_entries;
    int cap_entries;
    ini_section *sections;
    int n_sections;
    int cap_sections;
    int errors;  /* errors found so far in this document */
    ini_index entry_index;   /* (section, key) -> entry: O(1) duplicate checks and look-ups */
    ini_index section_index; /* section name -> section */
} ini_doc;

/* Parse text (NUL-terminated) named `path` for messages. Returns the
 * number of errors (0 = clean). The doc must be freed with ini_free. */
int ini_parse(ini_doc *doc, const char *path, const char *text);
/* Read a file and parse it; an unreadable file (or a directory, or not a
 * regular file) is one error naming why. */
int ini_load_file(ini_doc *doc, const char *path);
void ini_free(ini_doc *doc);

/* Report an error at a line of this document (line 0: the file itself). */
void ini_error(ini_doc *doc, int line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

int ini_has_section(const ini_doc *doc, const char *section);
/* The line of section's header, 0 if there is none. */
int ini_section_line(const ini_doc *doc, const char *section);
const ini_entry *ini_find(const ini_doc *doc, const char *section, const char *key);

/* Typed getters. Return 1 on success; on failure report and return 0
 * (required) or return 0 silently and leave *out untouched (optional, key
 * absent). Range [min, max] inclusive. */
int ini_get_number(ini_doc *doc, const char *section, const char *key, int required,
                   double min, double max, double *out);
int ini_get_string(ini_doc *doc, const char *section, const char *key, int required,
                   char *out, size_t out_size);
/* One of a NULL-terminated list of words; *out = its index. */
int ini_get_enum(ini_doc *doc, const char *section, const char *key, int required,
                 const char *const *words, int *out);

/* Report every key in the given section or its sub-sections ("a" covers
 * [a] and [a.*]; NULL = all) that no getter read: unknown or misspelt keys. Returns the
 * number reported. */
int ini_report_unused(ini_doc *doc, const char *section_prefix);

/* List of section names starting with prefix, in file order. */
int ini_sections_with_prefix(const ini_doc *doc, const char *prefix, const char **names, int max_names);

#endif
