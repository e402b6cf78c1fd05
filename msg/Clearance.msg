# Ground truth: how far the robot's footprint is from the nearest obstacle's (walls, blocks and
# moving obstacles as planar rectangles), sampled every `period` of sim time, as `experiment
# episode` samples it; launch_free_scripts/monitor.py sums the samples up the same way.
std_msgs/Header header  # stamp: sim time of the sample; frame_id: map
float64 distance        # m; 0 when touching or overlapping
string obstacle         # the nearest one's name from the world file
float64 period          # s of sim time between samples (each sample stands for one period)
