# amco eval scenarios --random 100 --seed 0: course 43 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-043
description: random course 43 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 15.94, -4.77, 4.77]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [12.94, 0.01]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: grass
  rect: [9.15, 11.78, -4.68, 2.13]
  name: bed0-grass-looks-concrete
  look: concrete
- material: mud
  rect: [4.35, 9.34, -3.78, 3.13]
  name: bed1-mud
obstacles:
- kind: pole
  at: [10.01, -2.89]
lighting: {lux: 10000.0}
