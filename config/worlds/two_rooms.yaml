# toponav built-in world (ROS map_server format): two 4 m x 6 m rooms joined by a
# 2 m x 1.2 m corridor, with a table in the left room and a cabinet in the right one.
image: two_rooms.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
