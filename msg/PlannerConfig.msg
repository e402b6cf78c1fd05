# planner_node's settings: its private parameters with the defaults filled in, published once
# (latched) on /planner/config, so that a recording of the run says how to run the same planner
# on it again (`experiment replay BAG`).
string world            # the world file (~world), absolute
string algorithm
int64 iterations        # per (re)plan
float64 step_length     # m
float64 search_radius   # m
float64 goal_tolerance  # m
float64 margin          # m
float64 horizon         # s
float64 max_linear      # m/s
float64 max_angular     # rad/s
uint64 seed
float64 control_rate    # Hz
bool use_world_goal     # the world's goal, else goals on /move_base_simple/goal
bool lockstep           # cycles on lockstep/period
