# A vbrl qserver's status as a ROS 2 topic (/vbrl/status): what `ros2 topic echo /vbrl/status`
# and rqt show on the robot's network. Published with vbrl's own ServerStatus (idl/vbrl.idl),
# at start and at every tick of qserver (its checkpoint or progress period, the shorter). The fields before `roles` are the first role's (the
# shooter's) and the server's totals. docs/PROTOCOL.md "ROS 2 topics".

std_msgs/Header header  # stamp: wall-clock time of the snapshot; frame_id empty
string server_id        # "qserver-<host>-<hash of the store's path>"
float64 uptime_s        # seconds since this server started
uint64 learn_episodes   # learning episodes finished since the store was created
uint64 learn_goals
uint64 eval_episodes    # evaluation (greedy) episodes finished since this server started
uint64 eval_goals
uint64 updates          # Q updates applied (Asada et al.'s equation 3)
uint16 stage            # current curriculum stage, 0 first
uint16 stage_count
float64 stage_difficulty  # start difficulty d of the current stage, 0..1
float64 stage_success   # success rate over the stage's recent window, 0..1
float64 epsilon         # the exploration rate now, 0..1
uint32 agents           # agents with an episode under way or a mission granted, every role's
uint32 real_agents      # of them, those driving a real robot
uint64 real_episodes    # episodes real robots finished since this server started
uint64 real_goals
uint64 rejected         # bad messages refused, every reason
string state_layout     # the first role's layout: "paper", "rich" or a key=value spec
uint32 state_layout_code
uint32 state_count      # rows of the first role's Q table
RoleStatus[] roles      # every role, the first first
