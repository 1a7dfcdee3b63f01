# ROS 2's builtin_interfaces/msg/Time (Foxy .. Jazzy): a point in time as seconds and
# nanoseconds since an epoch (the Unix epoch for the system clock).

# Whole seconds.
int32 sec

# Nanoseconds past sec, 0 .. 999999999.
uint32 nanosec
