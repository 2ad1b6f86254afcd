/* The quarter-car FMU: the quarter car of `terratyre simulate` driven by an
 * applied-torque input, integrated with RK4 in fixed internal sub-steps of
 * the size the `step` parameter sets; any communication step. */
#include <math.h>
#include <string.h>

#include "fmu_common_variables.h"
#include "fmu_support.h"

enum {
    TORQUE_IN, SPEED0, OMEGA0, STEP,
    X, V, W, SLIP, HUB, SOIL, BODY, FZ, FX, MY, TORQUE, THETA_F, THETA_R, EFFICIENCY
};

#define VEH(name, key, unit, text) FMU_PAR(name, FMU_AT_VEHICLE, key, unit, text)

static const fmu_variable variables[] = {
    FMU_TERRAIN_TYRE_STAGE_VARIABLES,
    {"wheel_torque", FMU_STRING, FMU_PARAMETER, FMU_AT_TEXT, NULL, FMU_TEXT_WHEEL_TORQUE, NULL,
     "resisting torque of the wheel: shear (the soil's shear torque) or fx-r (the report's F_x r)", 0, 0},
    VEH("vehicle.body_mass", "body_mass", "kg", "quarter-car body mass M_q"),
    VEH("vehicle.wheel_mass", "wheel_mass", "kg", "wheel mass M_w"),
    VEH("vehicle.spring", "spring", "N/m", "suspension stiffness K_z"),
    VEH("vehicle.damper", "damper", "N.s/m", "suspension damping C_z"),
    VEH("vehicle.inertia", "inertia", "kg.m2", "wheel spin inertia I"),
    VEH("vehicle.air_density", "air_density", "kg/m3", "air density"),
    VEH("vehicle.frontal_area", "frontal_area", "m2", "frontal area A"),
    VEH("vehicle.drag_coefficient", "drag_coefficient", NULL, "drag coefficient C_d [-]"),
    VEH("vehicle.gravity", "gravity", "m/s2", "gravitational acceleration"),
    VEH("vehicle.slip_speed", "slip_speed", "m/s", "speed below which the slip is regularised"),
    FMU_LOCAL_PAR("initial_speed", SPEED0, "m/s", 0.0, 1e3, "forward speed at the start"),
    FMU_LOCAL_PAR("initial_omega", OMEGA0, "rad/s", 0.0, 1e4, "wheel speed at the start"),
    FMU_LOCAL_PAR("step", STEP, "s", 1e-7, 1.0, "internal RK4 sub-step (a communication step is cut into equal sub-steps no longer than this)"),
    FMU_IN("torque", TORQUE_IN, "N.m", -1e7, 1e7, "applied driving torque, held over each communication step"),
    FMU_OUT("x", X, "m", "distance travelled"),
    FMU_OUT("v", V, "m/s", "forward speed"),
    FMU_OUT("omega", W, "rad/s", "wheel angular speed"),
    FMU_OUT("slip", SLIP, NULL, "slip ratio [-]"),
    FMU_OUT("hub_sinkage", HUB, "m", "hub sinkage (wheel position, down)"),
    FMU_OUT("soil_sinkage", SOIL, "m", "rut depth"),
    FMU_OUT("body_position", BODY, "m", "quarter-car body position, down"),
    FMU_OUT("Fz", FZ, "N", "force of the soil on the wheel, ISO 8855 z (up)"),
    FMU_OUT("Fx", FX, "N", "force of the soil on the wheel, ISO 8855 x (forward): the drawbar pull"),
    FMU_OUT("My", MY, "N.m", "moment of the soil on the wheel about its axle, ISO 8855 y (left): negative "
                             "against a wheel spinning forward (the CLI's My_Nm with its sign turned)"),
    FMU_OUT("applied_torque", TORQUE, "N.m", "torque applied in the last step"),
    FMU_OUT("theta_f", THETA_F, "rad", "entry angle"),
    FMU_OUT("theta_r", THETA_R, "rad", "exit angle"),
    FMU_OUT("efficiency", EFFICIENCY, NULL, "tractive efficiency DP v / (M omega) [-]"),
};

static void defaults(fmu_instance *inst)
{
    inst->real[TORQUE_IN] = 1000.0; /* the report's Figure 17 */
    inst->real[SPEED0] = 1.0;
    inst->real[OMEGA0] = 2.5;
    inst->real[STEP] = 1e-3;
}

static fmi2Status outputs(fmu_instance *inst)
{
    tt_qc_output o;
    tt_error err;
    const tt_status st = tt_qc_output_at(&inst->qc, &inst->qstate, &o, &err);
    if (st != TT_OK && st != TT_IMMOBILISED) {
        fmu_log(inst, fmi2Error, "logStatusError", "%s", err.message);
        return fmi2Error;
    }
    inst->real[X] = o.x;
    inst->real[V] = o.v;
    inst->real[W] = o.omega;
    inst->real[SLIP] = o.slip;
    inst->real[HUB] = o.hub_sinkage;
    inst->real[SOIL] = o.soil_sinkage;
    inst->real[BODY] = o.body_position;
    inst->real[FZ] = o.Fz;
    inst->real[FX] = o.Fx;
    inst->real[MY] = -o.My; /* ISO 8855, as every output */
    inst->real[TORQUE] = o.torque;
    inst->real[THETA_F] = o.theta_f;
    inst->real[THETA_R] = o.theta_r;
    inst->real[EFFICIENCY] = o.efficiency;
    return fmi2OK;
}

static fmi2Status initialize(fmu_instance *inst)
{
    tt_quarter_car *qc = &inst->qc;
    memset(qc, 0, sizeof *qc);
    qc->soil = &inst->terrain.soil;
    qc->tyre = &inst->tyre;
    qc->model = &inst->tmodel;
    qc->vehicle = inst->vehicle;
    qc->torque.kind = TT_TORQUE_CONSTANT;
    qc->torque.value = inst->real[TORQUE_IN];
    qc->torque.limit = 1e7;
    qc->mode = TT_QC_COUPLED;
    qc->wheel_torque = (tt_wheel_torque)tt_choice_lookup(tt_choice(TT_CHOICE_WHEEL_TORQUE),
                                                         inst->text[FMU_TEXT_WHEEL_TORQUE]);
    tt_error err;
    if (tt_quarter_car_validate(qc, &err) != TT_OK) {
        fmu_log(inst, fmi2Error, "logStatusError", "%s", err.message);
        return fmi2Error;
    }
    tt_qc_init(&inst->qstate, inst->real[SPEED0], inst->real[OMEGA0]);
    inst->qstate.t = inst->time;
    return outputs(inst);
}

/* sub-steps of one fmi2DoStep: a bound, so an absurd step fails at once */
#define MAX_SUBSTEPS 1e7

static fmi2Status step(fmu_instance *inst, double t, double h)
{
    inst->qc.torque.value = inst->real[TORQUE_IN];
    /* equal sub-steps no longer than `step` (tt_qc_run owns the time) */
    const double steps = fmax(1.0, ceil(h / inst->real[STEP] - 1e-9));
    if (steps > MAX_SUBSTEPS) {
        fmu_log(inst, fmi2Error, "logStatusError",
                "a communication step of %g s needs %.3g RK4 sub-steps of %g s; at most %.0f per step",
                h, steps, inst->real[STEP], MAX_SUBSTEPS);
        return fmi2Error;
    }
    const tt_qc_integrator rk4 = {0, inst->real[STEP], 0.0, 0.0};
    double unused = 0.0;
    tt_error err;
    const long unstable_before = inst->qstate.unstable_steps;
    const tt_status st = tt_qc_run(&inst->qc, &inst->qstate, t + h, &rk4, &unused, &err);
    const int unstable = inst->qstate.unstable_steps > unstable_before;
    if (unstable)
        fmu_log(inst, fmi2Warning, "logStatusWarning",
                "%ld RK4 sub-steps up to t = %g s were beyond the stability limit (step x stiffness "
                "up to %.3g, stable below %.3g): the state is not to be trusted; set a smaller step",
                inst->qstate.unstable_steps - unstable_before, inst->qstate.t,
                inst->qstate.max_h_lambda, TT_QC_RK4_STABILITY);
    if (st == TT_IMMOBILISED) {
        inst->terminated = 1;
        inst->ended_at = inst->qstate.t;
        fmu_log(inst, fmi2Discard, "logEvents", "%s", err.message);
        outputs(inst);
        return fmi2Discard;
    }
    if (st != TT_OK) {
        fmu_log(inst, fmi2Error, "logStatusError", "%s", err.message);
        return fmi2Error;
    }
    const fmi2Status out = outputs(inst);
    return out == fmi2OK && unstable ? fmi2Warning : out;
}

const fmu_model fmu_this_model = {
    "terratyre_quarter_car",
    "terratyre quarter car on an off-road tyre in soft terrain: coupled vertical and horizontal dynamics "
    "driven by an applied torque (MODEL.md 11)",
    variables,
    sizeof variables / sizeof variables[0],
    10.0,
    0.01,
    defaults,
    initialize,
    step,
    outputs,
    0, /* the outputs are the state's: an input acts through the next step */
};
