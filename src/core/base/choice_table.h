/* Internal: the table of one choice list, defined by the layer that owns
 * the list (terrain.c the laws, model.c the model switches, ...), so that
 * no layer reads the names of a layer above it.  catalogue/choices.c
 * gathers the tables for tt_choice(). */
#ifndef TT_CORE_CHOICE_TABLE_H
#define TT_CORE_CHOICE_TABLE_H

#include "terratyre/choice.h"

#define TT_CHOICE_TEXT_(name, text, description) text,
#define TT_CHOICE_DESCRIPTION_(name, text, description) description,

/* Defines `const tt_choice_info object` from an X-macro list, with its key
 * in files and what it chooses. */
#define TT_CHOICE_TABLE(object, list, key, what)                                               \
    static const char *const object##_names[] = {list(TT_CHOICE_TEXT_)};                        \
    static const char *const object##_descriptions[] = {list(TT_CHOICE_DESCRIPTION_)};          \
    const tt_choice_info object = {key, what, TT_CHOICE_COUNT_OF(list), object##_names,          \
                                   object##_descriptions};

#endif
