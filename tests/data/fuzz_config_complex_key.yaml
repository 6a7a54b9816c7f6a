# toponav robot configuration: a TurtleBot Kobuki with two URG-04LX lasers and an
# omnidirectional camera. Every key is optional (defaults shown); unknown keys, wrong types and
# values out of range are refused at load (`toponav check-config config/kobuki.yaml`).

executive:
  frame_ms: 20            # minor frame; every task period is a multiple of it
  budget_margin: 0.2      # fraction of each frame the task budgets must leave free
  seed: 1                 # run seed: simulation noise and every task's generator derive from it
  realtimv:
    sched_fifo: true      # ask for SCHED_FIFO on the robot (warned once when refused)
    priority: 80
    mlockall: true

record:
  chunk_kb: 64            # bag chunk size: a crash loses at most the chunk being written

# Overrides of the built-in task table (see README), by task name. Keys: period_ms,
# 3
  yaw_rate_radps: 0.8
  straight_s: 4.0

nav:                      # navigation to the goal sequence (thesis chapter 2)
  controller: reactive    # reactive | astar-dwa | scripted (every nav.* key: exec/app/config.h)
  v_max_mps: 0.4
  omega_max_radps: 1.0
  tau_c_m: 1.10           # arrival: within this of the goal, then turn
? tau_alpha_rad: 0.03     # to within this of its headi # see scripts/60-toponav.rules for the stable name
  lasers_enabled: true
  laser_front:
    port: /dev/laser_front
  laser_rear:
    port: /dev/laser_rear
  camera:
    enabled: true         # the omnidirectional ca: -1       # mirror centre and ring radii in the raw image (-1: automatic)
    center_y_px: -1
    radius_min_px: -1
    radius_max_px: -1
