# Defaults of the config section backend.pybullet (validated by amco_pybullet.config); override with
# --set backend.pybullet.KEY=VALUE or a YAML file with a backend: pybullet: section.
# backend.pybullet:
gui: false
physics_hz: 500.0        # PD torque control and physics step rate
step_hz: 50.0            # one step(): a command is applied and an observation returned
camera_hz: 10.0          # RGB + label mask rate (the observation carries the latest frame)
max_exposure_s: 0.08     # the auto-exposure's cap (s); darker than that, gain up to 16×, then a darker image
lidar_beams: 72          # obstacle ranges: horizontal ray casts around the body
lidar_hz: 10.0           # scans a second: the VLP-16's default rotation (600 rpm), the paper's robot's lidar (issue 40)
lidar_range_m: 6.0
sunk_load_share: 0.5     # the soil carrying this share of the robot's weight under the trunk for 1 s: sunk
terrains: configs/terrains.yaml   # terrain library (materials: physics + look)
