# The building tours' config (config/scenarios/buildings/): the defaults, with
# - localization on keyframes: with no map, laser_loc matches each scan against the robot's own
#   earlier scans (a node every 0.8 m; tasks/localization/laser_loc_task.h), and the stack drives
#   on the EKF's pose, whose frame is the odom frame at the start, where the tours' goals are
#   given. Without it the goals drift against the walls with the odometry (see
#   docs/benchmarks.md, "Real buildings").
# - laser_loc's budget at 1.5 ms (its p99 on the tours is about 1.1 ms), so that A* + DWA's
#   12 ms fits the 20 ms frame beside it (16 ms with the 0.2 margin).
# - A* + DWA's costmap a 12 m window that follows the robot, as a local costmap does under a
#   global planner (here the guide). On a building the default 24 m window makes its A* flood
#   four times the cells when the fine grid finds the target blocked: p99 64-78 ms against its
#   12 ms budget on the Freiburg tours, 13-15 ms with 12 m, and more goals reached. Chosen on the
#   Freiburg tours (the tuning set).
#   scripts/bench_nav.sh config/scenarios/buildings --config config/buildings.yaml
nav:
  costmap_size_m: 12
localization:
  enabled: true
  keyframes: true
tasks:
  laser_loc: { budget_us: 1500 }
