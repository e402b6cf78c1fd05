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
bool use_world_goal     # the world's goal first, else the first goal of the move_base action
bool lockstep           # cycles on lockstep/period
# Fields some older recordings lack (`experiment replay` reads them as empty or zero):
string robot            # the world's robot it drives (World robots' name; its seed robotSeed)
float64 planner_patience  # s (~planner_patience; 0: for ever)
