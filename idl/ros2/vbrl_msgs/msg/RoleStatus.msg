# One role of a vbrl qserver (shooter, keeper, ...): its own table, layout and curriculum.
# Part of vbrl_msgs/msg/Status; the same fields as vbrl's own RoleStatus (idl/vbrl.idl).

string name             # "shooter", "keeper", ...
string state_layout     # the layout its agents discretise in: "paper", "rich" or a key=value spec
uint32 state_layout_code  # that layout's wire code (StateLayout::code())
uint32 state_count      # rows of the role's Q table
uint64 learn_episodes   # learning episodes finished since the store was created
uint64 learn_goals      # of them, those the role's reward counted a success (a goal, a save)
uint16 stage            # current curriculum stage, 0 first
uint16 stage_count
float64 stage_success   # success rate over the stage's recent window, 0..1
float64 epsilon         # the exploration rate now, 0..1
uint32 agents           # agents of this role with an episode under way or a mission granted
