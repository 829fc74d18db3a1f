# Concrete only: for tests and calibration.
name: flat
description: concrete only, no obstacles
bounds: [-3, 30, -5, 5]
base: concrete
start: [0, 0, 0]
goal: [10, 0]
time_limit_s: 60
stuck_s: 10
