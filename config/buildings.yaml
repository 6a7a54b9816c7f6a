# The building tours' config (config/scenarios/buildings/): the defaults, with
# - localization on keyframes: with no map, laser_loc matches each scan against the robot's own
#   earlier scans (a node every 0.8 m; tasks/localization/laser_loc_task.h), and the stack drives
#   on the EKF's pose, whose frame is the odom frame at the start, where the tours' goals are
#   given. Without it the goals drift against the walls with the odometry (see
#   docs/benchmarks/navigation.md, "Real buildings").
# - A* + DWA's A* on the drive task's worker (nav.astar_on_worker), so that its drive row (7 ms)
#   fits the 20 ms frame beside localization (inline, its 12 ms does not). Chosen on the
#   Freiburg tours (the tuning set): 38 of 44 goals against 23 inline.
# - A* + DWA's costmap a 12 m window that follows the robot, as a local costmap does under a
#   global planner (here the guide). On a building the default 24 m window makes its A* flood
#   four times the cells when the fine grid finds the target blocked: p99 64-78 ms against its
#   12 ms budget on the Freiburg tours, 13-15 ms with 12 m, and more goals reached. Chosen on the
#   Freiburg tours.
#   scripts/bench_nav.sh config/scenarios/buildings --config config/buildings.yaml
nav:
  costmap_size_m: 12
  astar_on_worker: true
localization:
  enabled: true
  keyframes: true
