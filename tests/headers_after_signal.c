/* Every public header compiles after <signal.h> in gcc's default gnu mode
 * (0.1.0 named a parameter si_value, a macro there).  Built by the tests. */
#include <signal.h>

#include "terratyre/config_file.h"
#include "terratyre/contact.h"
#include "terratyre/model.h"
#include "terratyre/param.h"
#include "terratyre/quarter_car.h"
#include "terratyre/scenario.h"
#include "terratyre/sinkage.h"
#include "terratyre/status.h"
#include "terratyre/terrain.h"
#include "terratyre/terrain_library.h"
#include "terratyre/terratyre.h"
#include "terratyre/tyre.h"

int main(void)
{
    return tt_status_str(TT_OK)[0] ? 0 : 1;
}
