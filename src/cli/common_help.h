/* The --help text of the options every model subcommand shares. */
#ifndef TT_CLI_COMMON_HELP_H
#define TT_CLI_COMMON_HELP_H

#define CLI_TERRAIN_HELP                                                                       \
    "terrain:\n"                                                                               \
    "  --terrain NAME        library terrain (default \"LETE sand\"; case, spaces, - and _\n"    \
    "                        are ignored: lete-sand works)\n"                                  \
    "  --terrain-file FILE   read the library from FILE instead of the built-in one\n"           \
    "  --set KEY=VALUE       override one terrain value, SI units, phi in degrees\n"             \
    "                        (n kc kphi k1 k2 kc_prime kphi_prime gamma c phi K k0 Au c1 c2)\n"

#define CLI_MODEL_HELP                                                                         \
    "tyre:\n"                                                                                  \
    "  --tyre KEY=VALUE      radius [m] width [m] lug_height [m] lug_fraction [-]\n"            \
    "                        lug_friction [-] stiffness [N/m]\n"                               \
    "                        (default 0.4, 0.3, 0.03, 0.4, 0.5, 350000)\n"                     \
    "model (a stage, then switches that change it):\n"                                         \
    "  --stage NAME          front | return | wong-reece | tread | full (default full)\n"      \
    "  --pressure D          bekker-front | bekker-return | wong-reece\n"                      \
    "  --exit E              none | return | lambda     --lambda X  rear sinkage ratio\n"      \
    "  --theta-m REF         total (the report) | entry (classic Wong-Reece)\n"                \
    "  --tread on|off        --base-shear janosi|literal\n"                                    \
    "  --pneumatic on|off    --passes N  (0: converge, default; 3: the report's loop)\n"       \
    "  --nodes N             Gauss-Legendre nodes per contact segment (default 16)\n"          \
    "  --sinkage-limit F     largest hub sinkage as a fraction of r (default 0.5)\n"           \
    "  --model KEY=VALUE     any numeric model setting (pneumatic_tol, sinkage_tol, ...)\n"

#endif
