# sim_node in lockstep: everything of the period that starts at header.stamp is out (clock, odometry,
# tf, and every scan up to this moment), and the simulation waits for the lockstep/cmd_vel whose
# header.stamp equals this one before it steps on.
std_msgs/Header header
time last_scan    # stamp of the latest scan published (zero before the first)
