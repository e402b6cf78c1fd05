# Ground truth of the world's moving obstacles (for evaluation; the planner senses obstacles).
std_msgs/Header header           # frame_id: map
string[] names
geometry_msgs/Pose[] poses       # base_link of each obstacle
geometry_msgs/Twist[] twists     # map frame
