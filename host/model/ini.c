/*
 * ini.c — data-file reader. See ini.h for the format and error contract.
 */
#include "ini.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numtext.h"

void ini_error(ini_doc *doc, int line, const char *fmt, ...)
{
    va_list ap;
    if (line > 0) {
        fprintf(stderr, "%s:%d: error: ", doc->path, line);
    } else {
        fprintf(stderr, "%s: error: ", doc->path);
    }
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    doc->errors++;
}

static char *trim(char *s)
{
    char *end;
    while (*s != '\0' && isspace((unsigned char)*s)) {
        s++;
    }
    end = s + strlen(s);
    while (end > s && isspace((unsigned char)end[-1])) {
        end--;
    }
    *end = '\0';
    return s;
}

static int valid_name(const char *s)
{
    if (*s == '\0') {
        return 0;
    }
    for (; *s != '\0'; ++s) {
        if (!(isalnum((unsigned char)*s) || *s == '_' || *s == '.' || *s == '-')) {
            return 0;
        }
    }
    return 1;
}

static int push_entry(ini_doc *doc, const ini_entry *e)
{
    if (doc->n_entries == doc->cap_entries) {
        int cap = doc->cap_entries ? 2 * doc->cap_entries : 64;
        ini_entry *p = realloc(doc->entries, (size_t)cap * sizeof *p);
        if (p == NULL) {
            ini_error(doc, e->line, "out of memory");
            return 0;
        }
        doc->entries = p;
        doc->cap_entries = cap;
    }
    doc->entries[doc->n_entries++] = *e;
    return 1;
}

static int push_section(ini_doc *doc, const char *name, int line)
{
    if (doc->n_sections == doc->cap_sections) {
        int cap = doc->cap_sections ? 2 * doc->cap_sections : 16;
        ini_section *p = realloc(doc->sections, (size_t)cap * sizeof *p);
        if (p == NULL) {
            ini_error(doc, line, "out of memory");
            return 0;
        }
        doc->sections = p;
        doc->cap_sections = cap;
    }
    snprintf(doc->sections[doc->n_sections].name, INI_NAME_MAX, "%s", name);
    doc->sections[doc->n_sections].line = line;
    doc->n_sections++;
    return 1;
}

static const ini_section *find_section(const ini_doc *doc, const char *name)
{
    int i;
    for (i = 0; i < doc->n_sections; ++i) {
        if (strcmp(doc->sections[i].name, name) == 0) {
            return &doc->sections[i];
        }
    }
    return NULL;
}

int ini_parse(ini_doc *doc, const char *path, const char *text)
{
    char current[INI_NAME_MAX] = "";
    int line_no = 0;
    const char *p = text;
    memset(doc, 0, sizeof *doc);
    snprintf(doc->path, sizeof doc->path, "%s", path);
    while (*p != '\0') {
        char buf[1024];
        size_t len = 0;
        char *s;
        char *semi;
        char *eq;
        line_no++;
        while (p[len] != '\0' && p[len] != '\n') {
            len++;
        }
        if (len >= sizeof buf) {
            ini_error(doc, line_no, "line longer than %zu characters", sizeof buf - 1);
            p += len;
            if (*p == '\n') {
                p++;
            }
            continue;
        }
        memcpy(buf, p, len);
        buf[len] = '\0';
        p += len;
        if (*p == '\n') {
            p++;
        }
        if (len > 0 && buf[len - 1] == '\r') {
            buf[len - 1] = '\0';
        }
        s = trim(buf);
        if (*s == '\0' || *s == '#') {
            continue;
        }
        if (*s == '[') {
            char *close = strchr(s, ']');
            char *name;
            if (close == NULL) {
                ini_error(doc, line_no, "section header without closing ']'");
                continue;
            }
            if (*trim(close + 1) != '\0' && *trim(close + 1) != '#' && *trim(close + 1) != ';') {
                ini_error(doc, line_no, "text after section header");
            }
            *close = '\0';
            name = trim(s + 1);
            if (!valid_name(name) || strlen(name) >= INI_NAME_MAX) {
                ini_error(doc, line_no, "invalid section name '%s'", name);
                continue;
            }
            {
                const ini_section *prev = find_section(doc, name);
                if (prev != NULL) {
                    ini_error(doc, line_no, "duplicate section [%s] (first at line %d)", name, prev->line);
                }
            }
            snprintf(current, sizeof current, "%s", name);
            push_section(doc, name, line_no);
            continue;
        }
        eq = strchr(s, '=');
        if (eq == NULL) {
            ini_error(doc, line_no, "expected 'key = value ; source', got '%.60s'", s);
            continue;
        }
        if (current[0] == '\0') {
            ini_error(doc, line_no, "key outside any [section]");
            continue;
        }
        *eq = '\0';
        {
            ini_entry e;
            char *key = trim(s);
            char *value;
            char *source = NULL;
            int i;
            memset(&e, 0, sizeof e);
            semi = strchr(eq + 1, ';');
            if (semi != NULL) {
                *semi = '\0';
                source = trim(semi + 1);
            }
            value = trim(eq + 1);
            if (!valid_name(key) || strlen(key) >= INI_NAME_MAX) {
                ini_error(doc, line_no, "invalid key name '%s'", key);
                continue;
            }
            if (*value == '\0') {
                ini_error(doc, line_no, "key '%s' has no value", key);
                continue;
            }
            if (strlen(value) >= INI_VALUE_MAX) {
                ini_error(doc, line_no, "value of '%s' too long", key);
                continue;
            }
            if (source == NULL || *source == '\0') {
                ini_error(doc, line_no, "value of '%s' has no source: end the line with '; <thesis table/section>'", key);
                continue;
            }
            for (i = 0; i < doc->n_entries; ++i) {
                if (strcmp(doc->entries[i].section, current) == 0 && strcmp(doc->entries[i].key, key) == 0) {
                    ini_error(doc, line_no, "duplicate key '%s' in [%s] (first at line %d)", key, current,
                              doc->entries[i].line);
                    break;
                }
            }
            if (i < doc->n_entries) {
                continue;
            }
            snprintf(e.section, sizeof e.section, "%s", current);
            snprintf(e.key, sizeof e.key, "%s", key);
            snprintf(e.value, sizeof e.value, "%s", value);
            snprintf(e.source, sizeof e.source, "%s", source);
            e.line = line_no;
            push_entry(doc, &e);
        }
    }
    return doc->errors;
}

int ini_load_file(ini_doc *doc, const char *path)
{
    FILE *f = fopen(path, "rb");
    char *text;
    long size;
    size_t got;
    int errors;
    if (f == NULL) {
        memset(doc, 0, sizeof *doc);
        snprintf(doc->path, sizeof doc->path, "%s", path);
        ini_error(doc, 0, "cannot open: %s", strerror(errno));
        return doc->errors;
    }
    if (fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        memset(doc, 0, sizeof *doc);
        snprintf(doc->path, sizeof doc->path, "%s", path);
        ini_error(doc, 0, "cannot read");
        return doc->errors;
    }
    text = malloc((size_t)size + 1u);
    if (text == NULL) {
        fclose(f);
        memset(doc, 0, sizeof *doc);
        snprintf(doc->path, sizeof doc->path, "%s", path);
        ini_error(doc, 0, "out of memory");
        return doc->errors;
    }
    got = fread(text, 1, (size_t)size, f);
    fclose(f);
    text[got] = '\0';
    errors = ini_parse(doc, path, text);
    if (got != (size_t)size) {
        ini_error(doc, 0, "short read");
        errors = doc->errors;
    } else if (strlen(text) != got) {
        ini_error(doc, 0, "file contains NUL bytes (binary file?)");
        errors = doc->errors;
    }
    free(text);
    return errors;
}

void ini_free(ini_doc *doc)
{
    free(doc->entries);
    free(doc->sections);
    doc->entries = NULL;
    doc->sections = NULL;
    doc->n_entries = 0;
    doc->n_sections = 0;
}

int ini_has_section(const ini_doc *doc, const char *section)
{
    return find_section(doc, section) != NULL;
}

const ini_entry *ini_find(const ini_doc *doc, const char *section, const char *key)
{
    int i;
    for (i = 0; i < doc->n_entries; ++i) {
        if (strcmp(doc->entries[i].section, section) == 0 && strcmp(doc->entries[i].key, key) == 0) {
            return &doc->entries[i];
        }
    }
    return NULL;
}

static ini_entry *find_mut(ini_doc *doc, const char *section, const char *key)
{
    return (ini_entry *)ini_find(doc, section, key);
}

static int missing(ini_doc *doc, const char *section, const char *key, int required)
{
    if (required) {
        const ini_section *s = find_section(doc, section);
        if (s != NULL) {
            ini_error(doc, s->line, "[%s] is missing required key '%s'", section, key);
        } else {
            ini_error(doc, 0, "missing section [%s] (needed for '%s')", section, key);
        }
    }
    return 0;
}

int ini_get_number(ini_doc *doc, const char *section, const char *key, int required,
                   double min, double max, double *out)
{
    ini_entry *e = find_mut(doc, section, key);
    numtext_status st;
    double v = 0.0;
    if (e == NULL) {
        return missing(doc, section, key, required);
    }
    e->used = 1;
    st = numtext_real(e->value, &v);
    if (st == NUMTEXT_SYNTAX) {
        ini_error(doc, e->line, "'%s' must be a number, got '%s'", key, e->value);
        return 0;
    }
    if (st != NUMTEXT_OK) {
        ini_error(doc, e->line, "'%s' = '%s' %s", key, e->value, numtext_problem(st));
        return 0;
    }
    if (v < min || v > max) {
        ini_error(doc, e->line, "'%s' = %g is out of range [%g, %g]", key, v, min, max);
        return 0;
    }
    *out = v;
    return 1;
}

int ini_get_string(ini_doc *doc, const char *section, const char *key, int required,
                   char *out, size_t out_size)
{
    ini_entry *e = find_mut(doc, section, key);
    if (e == NULL) {
        return missing(doc, section, key, required);
    }
    e->used = 1;
    if (strlen(e->value) >= out_size) {
        ini_error(doc, e->line, "'%s' is too long", key);
        return 0;
    }
    snprintf(out, out_size, "%s", e->value);
    return 1;
}

int ini_get_enum(ini_doc *doc, const char *section, const char *key, int required,
                 const char *const *words, int *out)
{
    ini_entry *e = find_mut(doc, section, key);
    int i;
    if (e == NULL) {
        return missing(doc, section, key, required);
    }
    e->used = 1;
    for (i = 0; words[i] != NULL; ++i) {
        if (strcmp(words[i], e->value) == 0) {
            *out = i;
            return 1;
        }
    }
    {
        char list[512] = "";
        for (i = 0; words[i] != NULL; ++i) {
            strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1u);
            strncat(list, words[i], sizeof list - strlen(list) - 1u);
        }
        ini_error(doc, e->line, "'%s' = '%s' is not one of: %s", key, e->value, list);
    }
    return 0;
}

int ini_report_unused(ini_doc *doc, const char *section_prefix)
{
    int i;
    int n = 0;
    for (i = 0; i < doc->n_entries; ++i) {
        ini_entry *e = &doc->entries[i];
        if (e->used) {
            continue;
        }
        if (section_prefix != NULL) {
            size_t n_pre = strlen(section_prefix);
            int same = strcmp(e->section, section_prefix) == 0;
            int child = strncmp(e->section, section_prefix, n_pre) == 0 && e->section[n_pre] == '.';
            if (!same && !child) {
                continue;
            }
        }
        ini_error(doc, e->line, "unknown key '%s' in [%s]", e->key, e->section);
        e->used = 1; /* report once */
        n++;
    }
    return n;
}

int ini_sections_with_prefix(const ini_doc *doc, const char *prefix, const char **names, int max_names)
{
    int i;
    int n = 0;
    for (i = 0; i < doc->n_sections; ++i) {
        if (strncmp(doc->sections[i].name, prefix, strlen(prefix)) == 0) {
            if (n < max_names) {
                names[n] = doc->sections[i].name;
            }
            n++;
        }
    }
    return n;
}
