/* Internal: what an FMU of terratyre is made of.  One generic
 * implementation of the fmi2 functions (fmu_instance.c) serves both FMUs;
 * each model file (fmu_tyre.c, fmu_quarter_car.c) defines fmu_this_model:
 * its variables and hooks.  The variable table is also what
 * modelDescription.xml is written from (fmu_describe.c), so the two cannot
 * disagree. */
#ifndef TT_FMU_MODEL_H
#define TT_FMU_MODEL_H

#include "fmi2.h"
#include "terratyre/quarter_car.h"
#include "terratyre/terrain_library.h"

typedef enum { FMU_REAL, FMU_INTEGER, FMU_BOOLEAN, FMU_STRING } fmu_type;
typedef enum { FMU_PARAMETER, FMU_INPUT, FMU_OUTPUT } fmu_causality;

/* where a variable lives: a core parameter struct (by its param-table key)
 * or one of the instance's own slots */
typedef enum {
    FMU_AT_TYRE,
    FMU_AT_VEHICLE,
    FMU_AT_SOIL,  /* the explicit terrain, when terrain_from_library is false */
    FMU_AT_MODEL, /* tt_model numeric settings */
    FMU_AT_REAL,  /* inst->real[slot] */
    FMU_AT_FLAG,  /* inst->flag[slot] */
    FMU_AT_TEXT   /* inst->text[slot] */
} fmu_place;

typedef struct fmu_variable {
    const char *name;
    fmu_type type;
    fmu_causality causality;
    fmu_place place;
    const char *key; /* param key for the core structs */
    int slot;        /* for the instance's own slots */
    const char *unit;
    const char *description;
    double lo, hi; /* allowed range of the instance's own real slots */
} fmu_variable;

enum { FMU_TEXT_TERRAIN, FMU_TEXT_STAGE, FMU_TEXT_WHEEL_TORQUE, FMU_TEXTS };
enum { FMU_FLAG_FROM_LIBRARY, FMU_FLAG_USE_HEIGHT, FMU_FLAG_USE_LATERAL_SPEED, FMU_FLAGS };
#define FMU_REALS 48
#define FMU_TEXT_SIZE 64

typedef enum { FMU_INSTANTIATED, FMU_INITIALIZATION, FMU_STEPPING, FMU_TERMINATED, FMU_FAILED } fmu_phase;

typedef struct fmu_instance {
    const struct fmu_model *model;
    fmi2CallbackFunctions cb;
    char name[128];
    int logging;
    fmu_phase phase;
    double time;
    double stop_time;    /* fmi2SetupExperiment's stop time [s] (INFINITY: none) */
    int terminated;      /* the model ended the run (immobilised) */
    double ended_at;     /* the time of the state the model ended with [s] */
    tt_terrain_library library;
    tt_terrain_entry terrain; /* resolved at initialisation */
    tt_terrain soil;          /* explicit terrain values */
    tt_tyre tyre;
    tt_model tmodel;
    tt_vehicle vehicle;
    double real[FMU_REALS];
    int flag[FMU_FLAGS];
    char text[FMU_TEXTS][FMU_TEXT_SIZE];
    int dirty; /* inputs changed since the outputs were computed */
    char soil_given[64]; /* the last soil.* parameter set ("": none): refused with a library terrain */
    double r_star, r_star_slope; /* the tyre FMU's warm start (tt_contact) */
    tt_quarter_car qc;
    tt_qc_state qstate;
} fmu_instance;

typedef struct fmu_model {
    const char *identifier, *description; /* the GUID is derived from the interface: fmu_guid */
    const fmu_variable *variables;
    size_t count;
    double stop_time, step_size; /* the DefaultExperiment */
    void (*defaults)(fmu_instance *inst);
    fmi2Status (*initialize)(fmu_instance *inst);
    fmi2Status (*step)(fmu_instance *inst, double t, double h);
    fmi2Status (*outputs)(fmu_instance *inst);
    int direct_feedthrough; /* 1: the outputs follow the inputs at once (ModelStructure) */
} fmu_model;

extern const fmu_model fmu_this_model;

#endif
