/*
 * data_src.c — embedded or on-disk data files. See data_src.h.
 */
#include "data_src.h"

#include <stdio.h>
#include <string.h>

const char *data_embedded_text(const char *rel_path)
{
    const embedded_file *f;
    for (f = embedded_files; f->path != NULL; ++f) {
        if (strcmp(f->path, rel_path) == 0) {
            return f->text;
        }
    }
    return NULL;
}

int data_load(ini_doc *doc, const char *data_root, const char *rel_path)
{
    if (data_root == NULL) {
        const char *text = data_embedded_text(rel_path);
        if (text == NULL) {
            memset(doc, 0, sizeof *doc);
            snprintf(doc->path, sizeof doc->path, "%s", rel_path);
            ini_error(doc, 0, "not in the embedded data");
            return doc->errors;
        }
        return ini_parse(doc, rel_path, text);
    }
    {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", data_root, rel_path);
        return ini_load_file(doc, path);
    }
}
