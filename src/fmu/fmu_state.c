/* FMU state save and restore (FMI 2.0 section 2.1.8) for masters that roll
 * back: a state is a copy of the instance's values (parameters, inputs,
 * outputs, the quarter car's state with its integrator history and the
 * warm starts), so a restored run is bit-identical to an uninterrupted
 * one.  Its serialised form is versioned, carries the GUID and its size,
 * and ends in a checksum: a foreign, truncated or corrupted buffer is
 * refused. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_support.h"

#define STATE_MAGIC "ttfmust"
#define STATE_VERSION 1u

typedef struct saved_state {
    char magic[8];
    uint32_t version, reserved;
    uint64_t payload; /* sizeof(fmu_instance) */
    char guid[64];
    fmu_instance values;
} saved_state;

/* FNV-1a over the bytes: the serialised form's checksum */
static uint64_t checksum(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; ++i)
        h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

static void capture(const fmu_instance *inst, saved_state *s)
{
    memset(s, 0, sizeof *s);
    memcpy(s->magic, STATE_MAGIC, sizeof s->magic);
    s->version = STATE_VERSION;
    s->payload = sizeof(fmu_instance);
    fmu_guid(inst->model, s->guid);
    s->values = *inst;
    /* what belongs to this process, not to the state */
    memset(&s->values.cb, 0, sizeof s->values.cb);
    memset(&s->values.library, 0, sizeof s->values.library);
    s->values.model = NULL;
    s->values.qc.soil = NULL;
    s->values.qc.tyre = NULL;
    s->values.qc.model = NULL;
}

/* The state's values into the instance, keeping what is the process's. */
static void restore(fmu_instance *inst, const saved_state *s)
{
    const fmi2CallbackFunctions cb = inst->cb;
    const tt_terrain_library library = inst->library;
    const fmu_model *model = inst->model;
    char name[sizeof inst->name];
    memcpy(name, inst->name, sizeof name);
    const int logging = inst->logging;
    *inst = s->values;
    inst->cb = cb;
    inst->library = library;
    inst->model = model;
    memcpy(inst->name, name, sizeof name);
    inst->logging = logging;
    inst->qc.soil = &inst->terrain.soil;
    inst->qc.tyre = &inst->tyre;
    inst->qc.model = &inst->tmodel;
    inst->qc.path = NULL;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    fmu_instance *inst = (fmu_instance *)c;
    if (!inst || !state)
        return fmi2Error;
    saved_state *s = *state ? (saved_state *)*state : calloc(1, sizeof *s);
    if (!s) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "fmi2GetFMUstate: out of memory for a state of %zu bytes",
                sizeof *s);
        return fmi2Error;
    }
    capture(inst, s);
    *state = s;
    return fmi2OK;
}

/* A state this FMU made: its magic, version, payload size and GUID. */
static int ours(fmu_instance *inst, const saved_state *s, const char *what)
{
    char guid[FMU_GUID_SIZE];
    fmu_guid(inst->model, guid);
    if (memcmp(s->magic, STATE_MAGIC, sizeof s->magic) != 0 || s->version != STATE_VERSION ||
        s->payload != sizeof(fmu_instance) || strncmp(s->guid, guid, sizeof s->guid) != 0) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR,
                "%s: not a state of this FMU (%s, state format %u, %zu bytes): it was made by another FMU, "
                "another version, or it is corrupted", what, inst->model->identifier, STATE_VERSION,
                sizeof(fmu_instance));
        return 0;
    }
    return 1;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    fmu_instance *inst = (fmu_instance *)c;
    if (!inst || !state || !ours(inst, state, "fmi2SetFMUstate"))
        return fmi2Error;
    restore(inst, state);
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    fmu_instance *inst = (fmu_instance *)c;
    if (!inst || !state)
        return fmi2Error;
    if (*state)
        free(*state);
    *state = NULL;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    (void)state;
    if (!c || !size)
        return fmi2Error;
    *size = sizeof(saved_state) + sizeof(uint64_t);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    fmu_instance *inst = (fmu_instance *)c;
    if (!inst || !state || !bytes || !ours(inst, state, "fmi2SerializeFMUstate"))
        return fmi2Error;
    if (size < sizeof(saved_state) + sizeof(uint64_t)) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "fmi2SerializeFMUstate: a buffer of %zu bytes is shorter than "
                "the %zu fmi2SerializedFMUstateSize gives", size, sizeof(saved_state) + sizeof(uint64_t));
        return fmi2Error;
    }
    memcpy(bytes, state, sizeof(saved_state));
    const uint64_t sum = checksum((const unsigned char *)bytes, sizeof(saved_state));
    memcpy(bytes + sizeof(saved_state), &sum, sizeof sum);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    fmu_instance *inst = (fmu_instance *)c;
    if (!inst || !bytes || !state)
        return fmi2Error;
    uint64_t sum;
    if (size != sizeof(saved_state) + sizeof sum) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "fmi2DeSerializeFMUstate: %zu bytes, where a state of %s is "
                "%zu: truncated, or not this FMU's", size, inst->model->identifier, sizeof(saved_state) + sizeof sum);
        return fmi2Error;
    }
    memcpy(&sum, bytes + sizeof(saved_state), sizeof sum);
    if (sum != checksum((const unsigned char *)bytes, sizeof(saved_state))) {
        fmu_log(inst, fmi2Error, CATEGORY_ERROR, "fmi2DeSerializeFMUstate: the checksum does not match: the "
                "buffer is corrupted");
        return fmi2Error;
    }
    saved_state *s = calloc(1, sizeof *s);
    if (!s)
        return fmi2Error;
    memcpy(s, bytes, sizeof *s);
    if (!ours(inst, s, "fmi2DeSerializeFMUstate")) {
        free(s);
        return fmi2Error;
    }
    if (*state)
        free(*state);
    *state = s;
    return fmi2OK;
}
