/* ros2_wire.c: anchor for the vbrl_ros2_wire library; the generated ros2_types.c is compiled beside it. */
#include "ros2_types.h"
