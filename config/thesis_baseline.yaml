# The navigation as the thesis ran it, for its tables (docs/benchmarks/navigation.md): no
# localization without a map (the controllers drive on odometry), A* + DWA's A* inside its drive
# row (nav.astar_on_worker: false; it does not fit the frame beside localization) on a 24 m
# costmap window. The defaults are what a building needs; this file is for comparison only.
#   scripts/bench_nav.sh config/scenarios/nav --config config/thesis_baseline.yaml
nav:
  costmap_size_m: 24
  astar_on_worker: false
localization:
  keyframes: false
