# Easy: concrete, then a band of grass across the course.
name: two_patch
description: concrete then grass
bounds: [-3, 16, -5, 5]
base: concrete
start: [0, 0, 0]
goal: [9, 0]
time_limit_s: 60
stuck_s: 10
patches:
  - {material: grass, rect: [4, 16, -5, 5], name: grass}
