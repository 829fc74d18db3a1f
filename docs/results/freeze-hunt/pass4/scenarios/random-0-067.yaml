# amco eval scenarios --random 100 --seed 0: course 67 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-067
description: random course 67 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.4, -4.66, 4.66]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.4, -0.26]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [4.85, 9.9, -3.19, 2.82]
  name: bed0-rocks-looks-grass
  look: grass
- material: mulch
  rect: [1.91, 4.4, -4.22, 3.82]
  name: bed1-mulch-looks-rocks
  look: rocks
- material: gravel
  rect: [6.21, 9.68, -3.57, 1.55]
  name: bed2-gravel-looks-bush
  look: bush
- material: mulch
  rect: [2.24, 6.17, -3.47, 4.61]
  name: bed3-mulch
- material: dirt
  rect: [3.45, 4.56, -3.47, 4.61]
  name: path3-dirt
obstacles:
- kind: bush
  at: [10.86, 4.01]
- kind: boulder
  at: [3.1, -2.74]
lighting: {lux: 10000.0}
