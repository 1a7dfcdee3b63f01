/* wire.c: anchor for the vbrl_wire library; the generated vbrl.c is compiled beside it. */
#include "vbrl.h"
