# ROS 2's std_msgs/msg/Header (Foxy .. Jazzy): standard metadata of stamped data. It replaces
# ROS 1's Header of Debian's ros-std-msgs, which also carries a uint32 seq and a ROS 1 `time`.

# When the data was taken (two-integer time since the epoch of the publisher's clock).
builtin_interfaces/Time stamp

# The coordinate frame the data is in.
string frame_id
