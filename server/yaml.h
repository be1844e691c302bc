/*
 * yaml.h — a small, deterministic JSON-to-YAML emitter, used to produce
 * api/openapi.yaml from api/openapi.json (the source of truth).
 */
#ifndef PD_YAML_H
#define PD_YAML_H

#include <jansson.h>
#include <stdio.h>

/* pd_yaml_emit: write v as a YAML 1.2 document (block style, two-space
 * indent, keys in document order) to f.  Strings are double-quoted (JSON
 * escapes are valid YAML) unless they are plain-safe, or, when they contain
 * newlines, written as literal blocks.  Returns 0, or -1 on a write error. */
int pd_yaml_emit(json_t *v, FILE *f);

#endif
