/*
 * models.c — the registry of physics models, in the order they are listed
 * (pendular_model_name).  Adding a model: define its pendular_model_type in a
 * file of its own, declare it in model.h, add one line here.
 */
#include <stdatomic.h>
#include <string.h>

#include "model.h"

static const pendular_model_type *const models[] = {
    &pendular_model_toroidal,
    &pendular_model_toroidal_newton,
    &pendular_model_young_laplace,
    &pendular_model_willett,
    &pendular_model_rabinovich,
    &pendular_model_yl_table,
    &pendular_model_auto,
};

/* pendular_model_count: how many models this build has. */
size_t pendular_model_count(void)
{
    return sizeof models / sizeof models[0];
}

/* pendular_model_name: the i-th model's static name, or NULL past the end. */
const char *pendular_model_name(size_t i)
{
    return i < pendular_model_count() ? models[i]->name : NULL;
}

/* pendular_model_find: the table of the model called name (NULL means the
 * default, "toroidal"), or NULL if there is none. */
const pendular_model_type *pendular_model_find(const char *name)
{
    static _Atomic size_t hint; /* the model last found, tried first: a lookup per solve */
    if (name == NULL) return models[0];
    size_t k = atomic_load_explicit(&hint, memory_order_relaxed);
    if (models[k]->name[0] == name[0] && strcmp(models[k]->name, name) == 0) return models[k];
    for (size_t i = 0; i < pendular_model_count(); i++)
        if (models[i]->name[0] == name[0] && strcmp(models[i]->name, name) == 0) {
            atomic_store_explicit(&hint, i, memory_order_relaxed);
            return models[i]; /* the first letter first */
        }
    return NULL;
}

/* pendular_model_known: 1 if name names a model, else 0 (NULL is not a name). */
int pendular_model_known(const char *name)
{
    return name != NULL && pendular_model_find(name) != NULL;
}
