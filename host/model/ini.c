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
#include <sys/stat.h>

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

/* look-up callbacks of the index: is entry / section `id` the name in ctx? */
typedef struct entry_name {
    const ini_doc *doc;
    const char *section;
    const char *key;
} entry_name;

static int same_entry(const void *ctx, int id)
{
    const entry_name *n = ctx;
    const ini_entry *e = &n->doc->entries[id];
    return strcmp(e->section, n->section) == 0 && strcmp(e->key, n->key) == 0;
}

static int same_section(const void *ctx, int id)
{
    const entry_name *n = ctx;
    return strcmp(n->doc->sections[id].name, n->section) == 0;
}

static int find_entry_id(const ini_doc *doc, const char *section, const char *key)
{
    entry_name n;
    n.doc = doc;
    n.section = section;
    n.key = key;
    return ini_index_find(&doc->entry_index, ini_hash2(section, key), same_entry, &n);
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
    if (ini_index_add(&doc->entry_index, ini_hash2(e->section, e->key), doc->n_entries) != 0) {
        ini_error(doc, e->line, "out of memory");
        return 0;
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
    if (ini_index_add(&doc->section_index, ini_hash2(name, NULL), doc->n_sections) != 0) {
        ini_error(doc, line, "out of memory");
        return 0;
    }
    snprintf(doc->sections[doc->n_sections].name, INI_NAME_MAX, "%s", name);
    doc->sections[doc->n_sections].line = line;
    doc->n_sections++;
    return 1;
}

static const ini_section *find_section(const ini_doc *doc, const char *name)
{
    entry_name n;
    int id;
    n.doc = doc;
    n.section = name;
    n.key = NULL;
    id = ini_index_find(&doc->section_index, ini_hash2(name, NULL), same_section, &n);
    return id >= 0 ? &doc->sections[id] : NULL;
}

/* "[name]": a new current section (current keeps the old one on an error) */
static void parse_section(ini_doc *doc, int line_no, char *s, char current[INI_NAME_MAX])
{
    char *close = strchr(s, ']');
    char *name;
    const ini_section *prev;
    if (close == NULL) {
        ini_error(doc, line_no, "section header without closing ']'");
        return;
    }
    if (*trim(close + 1) != '\0' && *trim(close + 1) != '#' && *trim(close + 1) != ';') {
        ini_error(doc, line_no, "text after section header");
    }
    *close = '\0';
    name = trim(s + 1);
    if (!valid_name(name) || strlen(name) >= INI_NAME_MAX) {
        ini_error(doc, line_no, "invalid section name '%s'", name);
        return;
    }
    prev = find_section(doc, name);
    if (prev != NULL) {
        ini_error(doc, line_no, "duplicate section [%s] (first at line %d)", name, prev->line);
    }
    snprintf(current, INI_NAME_MAX, "%s", name);
    if (prev == NULL) {
        push_section(doc, name, line_no);
    }
}

/* "key = value ; source" in section current */
static void parse_key(ini_doc *doc, int line_no, char *s, const char *current)
{
    ini_entry e;
    char *eq = strchr(s, '=');
    char *semi;
    char *key;
    char *value;
    char *source = NULL;
    int first;
    if (eq == NULL) {
        ini_error(doc, line_no, "expected 'key = value ; source', got '%.60s'", s);
        return;
    }
    if (current[0] == '\0') {
        ini_error(doc, line_no, "key outside any [section]");
        return;
    }
    *eq = '\0';
    key = trim(s);
    semi = strchr(eq + 1, ';');
    if (semi != NULL) {
        *semi = '\0';
        source = trim(semi + 1);
    }
    value = trim(eq + 1);
    if (!valid_name(key) || strlen(key) >= INI_NAME_MAX) {
        ini_error(doc, line_no, "invalid key name '%s'", key);
        return;
    }
    if (*value == '\0') {
        ini_error(doc, line_no, "key '%s' has no value", key);
        return;
    }
    if (strlen(value) >= INI_VALUE_MAX) {
        ini_error(doc, line_no, "value of '%s' too long", key);
        return;
    }
    if (source == NULL || *source == '\0') {
        ini_error(doc, line_no, "value of '%s' has no source: end the line with '; <thesis table/section>'", key);
        return;
    }
    first = find_entry_id(doc, current, key);
    if (first >= 0) {
        ini_error(doc, line_no, "duplicate key '%s' in [%s] (first at line %d)", key, current,
                  doc->entries[first].line);
        return;
    }
    memset(&e, 0, sizeof e);
    snprintf(e.section, sizeof e.section, "%s", current);
    snprintf(e.key, sizeof e.key, "%s", key);
    snprintf(e.value, sizeof e.value, "%s", value);
    snprintf(e.source, sizeof e.source, "%s", source);
    e.line = line_no;
    push_entry(doc, &e);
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
        size_t len = strcspn(p, "\n");
        char *s;
        line_no++;
        if (len >= sizeof buf) {
            ini_error(doc, line_no, "line longer than %zu characters", sizeof buf - 1);
            p += len + (p[len] == '\n');
            continue;
        }
        memcpy(buf, p, len);
        buf[len] = '\0';
        p += len + (p[len] == '\n');
        if (len > 0 && buf[len - 1] == '\r') {
            buf[len - 1] = '\0';
        }
        s = trim(buf);
        if (*s == '\0' || *s == '#') {
            continue;
        }
        if (*s == '[') {
            parse_section(doc, line_no, s, current);
        } else {
            parse_key(doc, line_no, s, current);
        }
    }
    return doc->errors;
}

static int load_error(ini_doc *doc, const char *path, const char *why)
{
    memset(doc, 0, sizeof *doc);
    snprintf(doc->path, sizeof doc->path, "%s", path);
    ini_error(doc, 0, "%s", why);
    return doc->errors;
}

/* the whole of a regular file, NUL-terminated, in *text (*len bytes); NULL and why on failure */
static char *read_all(FILE *f, size_t *len, const char **why)
{
    struct stat st;
    char *text;
    if (fstat(fileno(f), &st) != 0) {
        *why = "cannot read";
        return NULL;
    }
    if (S_ISDIR(st.st_mode)) {
        *why = "is a directory, not a data file";
        return NULL;
    }
    if (!S_ISREG(st.st_mode)) {
        *why = "is not a regular file";
        return NULL;
    }
    text = malloc((size_t)st.st_size + 1u);
    if (text == NULL) {
        *why = "out of memory";
        return NULL;
    }
    *len = fread(text, 1, (size_t)st.st_size, f);
    if (ferror(f) || *len != (size_t)st.st_size) {
        free(text);
        *why = "short read";
        return NULL;
    }
    text[*len] = '\0';
    return text;
}

int ini_load_file(ini_doc *doc, const char *path)
{
    FILE *f = fopen(path, "rb");
    const char *why = NULL;
    char *text;
    size_t got = 0;
    int errors;
    if (f == NULL) {
        char msg[128];
        snprintf(msg, sizeof msg, "cannot open: %s", strerror(errno));
        return load_error(doc, path, msg);
    }
    text = read_all(f, &got, &why);
    fclose(f);
    if (text == NULL) {
        return load_error(doc, path, why);
    }
    errors = ini_parse(doc, path, text);
    if (strlen(text) != got) {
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
    ini_index_free(&doc->entry_index);
    ini_index_free(&doc->section_index);
    doc->entries = NULL;
    doc->sections = NULL;
    doc->n_entries = 0;
    doc->n_sections = 0;
}

int ini_has_section(const ini_doc *doc, const char *section)
{
    return find_section(doc, section) != NULL;
}

int ini_section_line(const ini_doc *doc, const char *section)
{
    const ini_section *s = find_section(doc, section);
    return s != NULL ? s->line : 0;
}

const ini_entry *ini_find(const ini_doc *doc, const char *section, const char *key)
{
    int id = find_entry_id(doc, section, key);
    return id >= 0 ? &doc->entries[id] : NULL;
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
