# toponav robot configuration: a TurtleBot Kobuki with two URG-04LX lasers and an
# omnidirectional camera. Every key is optional (the ones shown here at their defaults; all of
# them, with ranges and units, in docs/configuration.md or `toponav check-config --list-keys`);
# unknown keys, wrong types and values out of range are refused at load
# (`toponav check-config config/kobuki.yaml`).

executive:
  frame_ms: 20            # minor frame; every task period is a multiple of it
  budget_margin: 0.2      # fraction of each frame the task budgets must leave free
  seed: 1                 # run seed: simulation noise and every task's generator derive from it
  realtime:
    sched_fifo: true      # ask for SCHED_FIFO on the robot (warned once when refused)
    priority: 80
    mlockall: true

record:
  chunk_kb: 64            # bag chunk size: a crash loses at most the chunk being written
  log_kb_per_s: 400       # the log's rate for the start's disk check (the demo writes ~350 kB/s)
  open_ended_s: 600       # the duration assumed for that check in a run until Ctrl-C
  keep_free_mb: 64        # recording stops here, leaving room for the map and the summary

# Overrides of the built-in task table (docs/architecture.md), by task name. Keys: period_ms,
# offset_ms, budget_us, criticality (critical|normal|background),
# overload (run_late|skip_next|degrade).
tasks:
  base_rx: { budget_us: 400 }

robot:
  wheel_base_m: 0.230
  wheel_radius_m: 0.035
  ticks_per_rev: 2578.33
  max_speed_mps: 0.7
  max_yaw_rate_radps: 3.14159
  max_accel_mps2: 0.5
  max_yaw_accel_radps2: 3.5
  use_gyro_heading: true  # heading from the gyro (as kobuki_ros), position from the wheels
  gyro_bias_tau_s: 60     # the gyro bias is learned while the wheels are still (0: off)
  radius_m: 0.177
  laser_front: { x_m: 0.10, y_m: 0.0, yaw_rad: 0.0 }
  laser_rear: { x_m: -0.10, y_m: 0.0, yaw_rad: 3.14159265 }

safety:
  cmd_timeout_s: 0.6      # no fresh velocity command for this long: stop
  base_timeout_s: 0.1     # no base feedback for this long: stop
  laser_timeout_s: 0.3    # no merged laser scan for this long: stop
  stop_distance_m: 0.08   # kept free ahead of the robot, on top of the braking distance

drive:                    # the scripted drive (nav.controller: scripted): a rounded square
  speed_mps: 0.3
  yaw_rate_radps: 0.8
  straight_s: 4.0

nav:                      # navigation to the goal sequence (thesis chapter 2)
  controller: reactive    # reactive | astar-dwa | scripted (every nav.* key: exec/app/config.h)
  v_max_mps: 0.4
  omega_max_radps: 1.0
  tau_c_m: 0.10           # arrival: within this of the goal, then turn
  tau_alpha_rad: 0.03     # to within this of its heading

localization:             # camera + laser localization fused by the EKF (thesis chapter 4)
  enabled: true           # on a saved map (--map M from --mission explore --save-map M), or
  keyframes: true         # with no map, driving to goals, on the robot's own scans (a node every 0.8 m)
  laser_every: 2          # every 2nd merged scan: 5 Hz
  camera_every_frames: 25 # 2 Hz
  match_degenerate_info: 2  # along a corridor's axis keep the EKF's prior, once anchored (0: off)
  match_spacing_m: 0.03   # refine with scan points at least this far apart (0: every point)
  give_up_s: 20           # no fix fused this long on the map: end the run, not_localized (0: never)

sim:
  duration_s: 60
  laser_noise_stddev_m: 0.005
  wheel_slip_stddev: 0.01
  gyro_noise_stddev_dps: 0.1
  gyro_bias_dps: 0.05

devices:
  base:
    port: /dev/kobuki     # see scripts/60-toponav.rules for the stable name
  lasers_enabled: true
  laser_front:
    port: /dev/laser_front
  laser_rear:
    port: /dev/laser_rear
  camera:
    enabled: true         # the omnidirectional camera (OpenCV VideoCapture index)
    index: 0
    center_x_px: -1       # mirror centre and ring radii in the raw image (-1: automatic)
    center_y_px: -1
    radius_min_px: -1
    radius_max_px: -1
