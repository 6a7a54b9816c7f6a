# The main job's tour on the map the robot explored (scripts/demo.sh): goal poses in the map's
# frame, which is the robot's odometry where the exploring mission started (the built-in world's
# centre, in the corridor). The tour visits the left room, crosses the corridor, tours the right
# room and comes back; each goal is routed over the explored map (toponav sim --map M --goals).
goals:
  - {x: -2.0, y: -1.8, yaw: 1.57}
  - {x: -2.0, y: 0.0, yaw: 0.0}
  - {x: 2.0, y: 0.0, yaw: 0.0}
  - {x: 3.5, y: 1.8, yaw: 1.57}
  - {x: 2.0, y: 1.8, yaw: 3.14}
  - {x: 2.0, y: -1.0, yaw: -1.57}
  - {x: -1.0, y: 0.0, yaw: 3.14}
  - {x: -4.0, y: -1.0, yaw: -1.57}
