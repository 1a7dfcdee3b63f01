# vbrl_ros2_wire: the ROS 2 message types vbrl reads and writes (camera images, Twist or TwistStamped, Odometry,
# and its own vbrl_msgs/Status, the qserver status it publishes on /vbrl/status), as C types and descriptors under rmw_cyclonedds' DDS names (sensor_msgs::msg::dds_::Image_ ...).
# At build time ros2_idl.py takes each type's .msg, translates it with ROS 2's own adapter
# (rosidl translate, Debian's rosidl-tools and python3-rosidl) and renames it as the rmw does; idlc
# compiles the one IDL file that gives. docs/PROTOCOL.md "ROS 2 topics" says what comes from where.
find_program(VBRL_ROSIDL rosidl REQUIRED DOC "ROS 2's interface tool (Debian: rosidl-tools)")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Debian's ros-*-msgs packages' message definitions (ROS 1's, the same as ROS 2's for the types
# below but for Header, whose ROS 2 form is in this folder with builtin_interfaces/Time). vbrl's own
# messages, vbrl_msgs/msg/*.msg, are in this folder too.
set(VBRL_ROS_MSG_DIR /usr/share CACHE PATH "folder with <package>/msg/<Type>.msg of the ROS message packages")

set(vbrl_ros2_messages
  sensor_msgs/Image sensor_msgs/CompressedImage
  geometry_msgs/Vector3 geometry_msgs/Twist geometry_msgs/TwistStamped geometry_msgs/Point geometry_msgs/Quaternion geometry_msgs/Pose
  geometry_msgs/PoseWithCovariance geometry_msgs/TwistWithCovariance
  nav_msgs/Odometry)
set(vbrl_ros2_specs
  builtin_interfaces/Time=${CMAKE_CURRENT_SOURCE_DIR}/builtin_interfaces/msg/Time.msg
  std_msgs/Header=${CMAKE_CURRENT_SOURCE_DIR}/std_msgs/msg/Header.msg
  vbrl_msgs/RoleStatus=${CMAKE_CURRENT_SOURCE_DIR}/vbrl_msgs/msg/RoleStatus.msg
  vbrl_msgs/Status=${CMAKE_CURRENT_SOURCE_DIR}/vbrl_msgs/msg/Status.msg)
set(vbrl_ros2_inputs ${CMAKE_CURRENT_SOURCE_DIR}/builtin_interfaces/msg/Time.msg ${CMAKE_CURRENT_SOURCE_DIR}/std_msgs/msg/Header.msg
  ${CMAKE_CURRENT_SOURCE_DIR}/vbrl_msgs/msg/RoleStatus.msg ${CMAKE_CURRENT_SOURCE_DIR}/vbrl_msgs/msg/Status.msg)
foreach(message ${vbrl_ros2_messages})
  string(REPLACE "/" "/msg/" msg_path ${message})
  set(msg_file ${VBRL_ROS_MSG_DIR}/${msg_path}.msg)
  if(NOT EXISTS ${msg_file})
    message(FATAL_ERROR "${message}: no ${msg_file} (Debian: ros-sensor-msgs, ros-geometry-msgs, ros-nav-msgs; or set VBRL_ROS_MSG_DIR)")
  endif()
  list(APPEND vbrl_ros2_specs ${message}=${msg_file})
  list(APPEND vbrl_ros2_inputs ${msg_file})
endforeach()

set(vbrl_ros2_idl ${CMAKE_CURRENT_BINARY_DIR}/ros2_types.idl)
add_custom_command(
  OUTPUT ${vbrl_ros2_idl}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ros2_idl.py --rosidl ${VBRL_ROSIDL}
          --work ${CMAKE_CURRENT_BINARY_DIR}/rosidl --output ${vbrl_ros2_idl} ${vbrl_ros2_specs}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros2_idl.py ${vbrl_ros2_inputs}
  COMMENT "ROS 2 message types: .msg -> rosidl translate -> rmw_cyclonedds names (ros2_types.idl)"
  VERBATIM)
idlc_generate(TARGET vbrl_ros2_idl FILES ${vbrl_ros2_idl} DEFAULT_EXTENSIBILITY final)
add_library(vbrl_ros2_wire STATIC ${CMAKE_CURRENT_SOURCE_DIR}/ros2_wire.c)
target_link_libraries(vbrl_ros2_wire PRIVATE vbrl_ros2_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(vbrl_ros2_wire PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
