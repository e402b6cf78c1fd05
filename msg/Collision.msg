# The simulated robot started touching something other than the ground.
std_msgs/Header header        # stamp: sim time of the first contact; frame_id: map
string obstacle               # a wall's, block's or moving obstacle's name from the world file
geometry_msgs/Point position  # a contact point, map frame
