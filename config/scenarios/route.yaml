# Navigation along a route on the topological map (thesis section 5.7). The goals are the survey
# tour that maps the two rooms (the reference nodes, 0.2 m apart, are the topological map); the
# robot then starts again and is routed to route_to over those nodes: nearest nodes, Dijkstra,
# a goal every metre with the heading of eq. 5.5, and route_to last. Needs localization
# (config/kobuki.yaml).
world: ../worlds/two_rooms.yaml
start: {x: 1.0, y: 1.0, yaw: 0.0}
goals:
  - {x: 3.0, y: 1.2, yaw: 1.57}
  - {x: 3.0, y: 3.0, yaw: 0.0}
  - {x: 5.0, y: 3.0, yaw: 0.0}
  - {x: 7.0, y: 3.0, yaw: 0.0}
  - {x: 8.5, y: 4.8, yaw: 1.57}
  - {x: 7.0, y: 4.8, yaw: 3.14}
route_to: {x: 7.0, y: 4.8, yaw: 3.14}
time_limit_s: 120
seed: 5
