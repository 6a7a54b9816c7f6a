# The main job's scenario: start in the left room, visit it, cross the corridor, tour the right
# room and come back. An obstacle appears in the right room during the run; the front laser
# drops out for half a second and the base's line sees a burst of garbage.
world: ../worlds/two_rooms.yaml
start: {x: 1.0, y: 1.0, yaw: 0.0}
goals:
  - {x: 3.0, y: 1.2, yaw: 1.57}
  - {x: 3.0, y: 3.0, yaw: 0.0}
  - {x: 5.0, y: 3.0, yaw: 0.0}
  - {x: 7.0, y: 3.0, yaw: 0.0}
  - {x: 8.5, y: 4.8, yaw: 1.57}
  - {x: 7.0, y: 4.8, yaw: 3.14}
  - {x: 7.0, y: 3.0, yaw: 3.14}
  - {x: 5.0, y: 3.0, yaw: 3.14}
  - {x: 2.5, y: 3.0, yaw: 3.14}
  - {x: 1.0, y: 2.0, yaw: -1.57}
obstacles:
  - {appear_s: 20.0, circle: {x: 8.6, y: 3.6, r: 0.15}}
faults:
  - {at_s: 12.0, device: laser_front, kind: dropout, duration_s: 0.5}
  - {at_s: 15.0, device: base, kind: corrupt, bytes: 200}
time_limit_s: 180
seed: 7
