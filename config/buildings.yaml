# The building tours' config (config/scenarios/buildings/): the defaults, with A* + DWA's costmap
# a 12 m window that follows the robot, as a local costmap does under a global planner (here the
# guide). On a building the default 24 m window makes its A* flood four times the cells when the
# fine grid finds the target blocked: p99 64-78 ms against its 12 ms budget on the Freiburg tours,
# 13-15 ms with 12 m, and more goals reached. Chosen on the Freiburg tours (the tuning set).
#   scripts/bench_nav.sh config/scenarios/buildings --config config/buildings.yaml
nav:
  costmap_size_m: 12
