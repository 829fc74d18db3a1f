# A short course for tests/test_replay_records.py: every ground law the simulator has within 2 m of the start
# (dry sand, wet sandy loam over a firm layer, grass canopy, concrete), an obstacle for the lidar.
name: replay_course
description: sand, wet sand, grass and concrete within 2 m of the start
bounds: [-2, 8, -3, 3]
base: concrete
start: [0, 0, 0]
goal: [6, 0]
time_limit_s: 30
stuck_s: 10
patches:
  - {material: sand, rect: [0.2, 0.7, -3, 3], name: sand}
  - {material: sand, rect: [0.7, 1.2, -3, 3], name: wet-sand,
     physics: {soil: sandy_loam_32, soil_depth: 0.08, drag: 80.0, drag_height: 0.0, friction: 0.5}}
  - {material: grass, rect: [1.2, 1.8, -3, 3], name: grass}
obstacles:
  - {kind: pole, at: [3.0, -1.0]}
