perception:
  grid_n: 40
  gamma: 1.0
  rescale_units: true
  ellipses: models/ellipses/default.yaml
  ellipse_confidence: 0.95
  reference:
    terrain: stable
    gait: trot
  features:
    signals:
    - joint_position.fl.hx
    - joint_position.fr.hx
    - joint_position.hl.hx
    - joint_position.hr.hx
    - joint_torque.fl.kn
    - joint_torque.fr.kn
    - joint_torque.hl.kn
    - joint_torque.hr.kn
    - battery_current
    stats:
    - mean
    - std
    window_s: 4.0
    hop_s: 0.5
  costs:
    obstacle: 255.0
    water: 255.0
    unknown: 127.0
  reliability:
    rho:
    - 0.299
    - 0.587
    - 0.114
    lambdas:
    - 0.0008
    - 0.001
    - 0.0025
    - 0.003
    haar_threshold: 35.0
    haar_min_zero: 0.05
    blur_net: models/blur/default.pt
  history:
    alpha: 4.5
    window_s: 10.0
    rate_hz: 2.0
  proprio_map:
    U: 127.0
    delta: 31.875
    range_m: 4.0
  gait_patch:
    ahead_m: 0.5
    size_m: 1.0
  camera:
    width: 320
    height: 240
    fx: 230.0
    fy: 230.0
    cx: 160.0
    cy: 120.0
    mount_height: 0.5
    mount_forward: 0.3
    pitch_deg: 20.0
  segmenter: models/seg/default.pt
  image_timeout_s: 0.5
planner:
  v_max: 0.6
  v_max_crawl: 0.09
  v_max_amble: 0.55
  omega_max: 0.2
  beta_goal: 2.4
  beta_obs: 3.2
  beta_sur: 0.05
  horizon_s: 2.0
  horizon_m: 1.5
  heading_weight: 0.5
  dt: 0.1
  v_samples: 7
  omega_samples: 15
  accel_v: 0.5
  accel_omega: 1.0
  grid_cell_m: 0.1
  grid_size_m: 12.0
  view_range_m: 6.0
  route: grid
  route_cell_m: 0.2
  route_lookahead_m: 2.0
  route_hysteresis: 0.05
  route_hz: 10.0
  route_rotate_deg: 45.0
  route_inflation_m: 1.0
  route_inflation_scaling: 10.0
method:
  name: amco
  use_reliability: true
  maps:
  - general
  - history
  - proprio
  surface: true
  gait: map
  rfc_data:
  - datasets/sim_proprio
  rfc_trees: 100
  obstacles: lidar
backend:
  name: pybullet
  pybullet:
    gui: false
    physics_hz: 500.0
    step_hz: 50.0
    camera_hz: 10.0
    max_exposure_s: 0.08
    lidar_beams: 72
    lidar_hz: 10.0
    lidar_range_m: 6.0
    sunk_load_share: 0.5
    terrains: configs/terrains.yaml
  replay:
    path: null
    rate: 0.0
    step_hz: 50.0
    tolerance_s: 0.3
    image_tolerance_s: null
    stamps: header
    start_s: 0.0
    end_s: null
    battery_current_scale: 1.0
    topics:
      image: camera/frontleft/image
      joint_states: joint_states
      battery: status/battery_states
      odometry: odometry
      feet: status/feet
      imu: imu
      cmd_vel: cmd_vel
  spot:
    hostname: ''
    port: null
    ca_cert: null
    image_source: null
    external_camera: null
    period_s: 0.1
    command_timeout_s: 0.6
    rpc_timeout_s: 1.0
    connect_timeout_s: 15.0
    stale_s: 0.5
    v_max: 0.6
    omega_max: 0.5
    power_off_on_close: true
scenario:
  name: null
  goal: null
episode:
  goal_tolerance_m: 0.5
  time_limit_s: null
  stale_observation_s: 0.5
run:
  root: runs
  name: ''
  seed: 0
  threads: 1
eval:
  methods:
  - amco
  - amco-no-reliability
  - amco-no-history
  - ganav
  - pronav
  - rfc
  - inbuilt
  scenarios:
  - scenario1
  - scenario2
  - scenario3
  - scenario4
  trials: 10
  quick_trials: 1
  quick_methods:
  - amco
  - ganav
  - inbuilt
  quick_scenarios:
  - scenario1
  - scenario3
  track_every: 5
  confidence: 0.95
