# amco eval scenarios --random 100 --seed 0: course 91 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-091
description: random course 91 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 11.43, -3.24, 3.24]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [8.43, -0.35]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [4.9, 7.64, -2.91, 2.57]
  name: bed0-mulch-looks-dirt
  look: dirt
- material: asphalt
  rect: [4.38, 7.96, -0.24, 2.37]
  name: bed1-asphalt
- material: mulch
  rect: [4.38, 7.96, 0.03, 0.92]
  name: path1-mulch
- material: mulch
  rect: [4.38, 6.17, 1.35, 2.24]
  name: path1-mulch-corner
- material: dirt
  rect: [2.11, 5.25, -2.9, 1.66]
  name: bed2-dirt-looks-asphalt
  look: asphalt
obstacles:
- kind: tree
  at: [6.71, -0.78]
- kind: boulder
  at: [4.28, 2.9]
- kind: pole
  at: [7.06, 1.98]
lighting: {lux: 10000.0}
