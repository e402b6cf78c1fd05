# planner_node's state, published at its control rate and on every change.
std_msgs/Header header        # stamp: (sim) time of the control cycle; frame_id: map
string state                  # idle, planning, following, replanning, reached, failed
string algorithm              # drrt, modified_rrt_star, ... (planner_node's ~algorithm)
bool has_goal
geometry_msgs/Point goal      # map frame
float64 distance_to_goal      # m from base_link to the goal; NaN without a goal or a pose
int64 replans                 # searches after the first plan for this goal
float64 first_plan_ms         # wall time of the first search for this goal
time last_replan_time         # when the last replan ran (zero before one)
float64 last_replan_ms        # its wall time
string last_replan_outcome    # reused (a path without drawing a sample), searched, failed; "" before one
string reason                 # why the last replan happened, or why planning failed
int32 tracked_obstacles       # moving obstacles tracked from /scan now
