#include "terratyre/version.h"

const char *tt_version(void)
{
    return TERRATYRE_VERSION;
}
