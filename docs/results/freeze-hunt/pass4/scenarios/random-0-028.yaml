# amco eval scenarios --random 100 --seed 0: course 28 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-028
description: random course 28 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.94, -4.97, 4.97]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [15.94, -1.72]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [4.0, 9.75, -4.63, 4.0]
  name: bed0-rocks
- material: mud
  rect: [9.67, 13.7, -4.39, 4.02]
  name: bed1-mud
obstacles:
- kind: bush
  at: [3.43, 4.05]
- kind: boulder
  at: [8.64, 4.34]
lighting: {lux: 10000.0}
