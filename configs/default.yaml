# AMCO default configuration: every parameter of the paper (§V-A) with the equation it belongs
# to, plus our own. Override with --config FILE (same shape, only the keys you change) and
# --set key.path=value. Unknown keys and wrong types are errors.

perception:
  grid_n: 40                 # eq. 1: n, cell size in pixels (paper: 40)
  gamma: 1.0                 # eq. 1: γ, area → cost scale (paper: 1); see rescale_units
  rescale_units: true        # re-derive γ and δ from the ellipse model so all maps share 0–255
                             # (docs/method.md "Units"); false uses gamma and proprio_map.delta as given
  ellipses: models/ellipses/default.yaml   # gait–terrain ellipse model (amco fit-ellipses)
  ellipse_confidence: 0.95   # ours: ellipse at this χ²(2 dof) confidence, area = π·k²·√det Σ
  reference:                 # ours (ProNav): the stable reference features are standardized against
    terrain: stable
    gait: trot
  features:                  # ours (ProNav): raw signals → window → feature vector → PCA → p
    signals:                 # default: 4 hip (hx) positions, 4 knee loads, battery current
      - joint_position.fl.hx
      - joint_position.fr.hx
      - joint_position.hl.hx
      - joint_position.hr.hx
      - joint_torque.fl.kn
      - joint_torque.fr.kn
      - joint_torque.hl.kn
      - joint_torque.hr.kn
      - battery_current
    stats: [mean, std]       # statistics of each signal over a window
    window_s: 4.0            # window length (s): whole gait cycles (trot 2.5 Hz, amble 2, the static crawl 2.7–3.5 s)
    hop_s: 0.5               # step between windows when fitting (s)
  costs:                     # ours: cost (0–255) of labels that are not terrain
    obstacle: 255.0
    water: 255.0
    unknown: 127.0           # sky / void: nothing known about it
  reliability:               # eq. 4
    rho: [0.299, 0.587, 0.114]                 # ρ1–ρ3, luma weights (paper)
    lambdas: [0.0008, 0.001, 0.0025, 0.003]    # λ1–λ4 (paper)
    haar_threshold: 35.0     # Tong et al. 2004 edge threshold
    haar_min_zero: 0.05      # Tong et al. 2004 MinZero
    blur_net: models/blur/default.pt   # blur regressor (amco train-blur) giving O; null: O = r_hwt
  history:                   # eq. 3
    alpha: 4.5               # α (paper: 4.5; used as is only with rescale_units: false, else 1: docs/method.md)
    window_s: 10.0           # ours: the sum runs over the last window_s seconds ...
    rate_hz: 2.0             # ... of samples taken at most rate_hz times a second
  proprio_map:               # eq. 5
    U: 127.0                 # U, cost of a moderate terrain (paper: 127)
    delta: 31.875            # δ, cost per unit of s (paper: 31.875); see rescale_units
    range_m: 4.0             # ours: d = ground distance from the robot / range_m, clipped to 1 (C_p fades to 0 there)
  gait_patch:                # eq. 2: predominant terrain of this ground patch picks g*
    ahead_m: 0.5             # ours: distance from the camera to the patch's near edge (m)
    size_m: 1.0              # paper: 1 m × 1 m
  camera:                    # ours: pinhole model for projections (patch, planner's sur)
    width: 320
    height: 240
    fx: 230.0
    fy: 230.0
    cx: 160.0
    cy: 120.0
    mount_height: 0.5        # m above the ground
    mount_forward: 0.3       # m ahead of the body centre
    pitch_deg: 20.0          # downward pitch
  segmenter: models/seg/default.pt   # a checkpoint (amco train-seg), or oracle (simulator only, for debugging)
  image_timeout_s: 0.5       # ours: a frame older than this is no image: ξ = 0 and proprioception carries the map

planner:                     # eq. 7–9
  v_max: 0.6                 # v_max (paper: 0.6 m/s)
  v_max_crawl: 0.09          # ours: the crawl is a static walk (issue 40): 0.09 m/s is what it holds
  v_max_amble: 0.55          # ours: the simulator's amble falls on rocks at 0.6 m/s while weaving (0.55 stands)
  omega_max: 0.2             # ω_max (paper: 0.2 rad/s)
  beta_goal: 2.4             # β1 (paper)
  beta_obs: 3.2              # β2 (paper)
  beta_sur: 0.05             # β3 (paper)
  horizon_s: 2.0             # ours: ΔT of each rollout (s) is at least this ...
  horizon_m: 1.5             # ... and long enough to cover this at the gait's top speed (crawl: 7.5 s)
  heading_weight: 0.5        # ours: goal term = distance of the rollout's end to the goal + this (m/rad) × heading error
  dt: 0.1                    # ours: rollout step (s) at v_max; a slower gait steps longer (same points per metre)
  v_samples: 7               # ours: samples of v in the dynamic window
  omega_samples: 15          # ours: samples of ω
  accel_v: 0.5               # ours: linear acceleration limit (m/s²) for the dynamic window
  accel_omega: 1.0           # ours: angular acceleration limit (rad/s²)
  grid_cell_m: 0.1           # ours: the planner's robot-centred ground grid of the coupled cost: cell size (m) ...
  grid_size_m: 12.0          # ... side (m), rolling with the robot; cells keep their cost after leaving the view
  view_range_m: 6.0          # ours: ground cells farther than this are not written from the image (too few pixels)
  route: grid                # ours (issue 28): grid = a minimum-cost route over the ground grid, whose look-ahead
                             # point the DWA aims at (Nav2's planner/controller split); none = the DWA alone, the
                             # planner of every run published before 2026-12-23 (docs/method.md "Routes")
  route_cell_m: 0.2          # ours: the route's cells (the ground grid's, coarsened; block mean of known cells)
  route_lookahead_m: 2.0     # ours: the DWA aims this far along the route (past the 1.5 m its arcs reach)
  route_hysteresis: 0.05     # ours: a new route replaces the old one only if cheaper by this fraction
  route_hz: 10.0             # ours: replans per second (the camera's rate)
  route_rotate_deg: 45.0     # Nav2 RPP's rotate_to_heading_min_angle default (0.785 rad): the look-ahead point farther
                             # off the heading than this: turn on the spot towards it (180 = never; docs/method.md
                             # "Routes", fix 6; 90 until 2026-12-25)
  route_inflation_m: 1.0     # ours: route cells within this of an obstacle point cost more (Nav2's inflation layer;
                             # 0 = none; docs/method.md "Five planner fixes", 3)
  route_inflation_scaling: 10.0  # Nav2's default cost_scaling_factor: 252·exp(−10·(d − reach)) cost units

method:                      # paper §V-B; presets in configs/methods/
  name: amco
  use_reliability: true      # false: ξ ≡ 1 (amco-no-reliability)
  maps: [general, history, proprio]   # the cost-map layers coupled by eq. 6 (C_g, C_h, C_p); leave one out: ≡ 0
  surface: true              # the planner's sur term reads the cost map (false: no vision in the planner)
  gait: map                  # map (eq. 2) | pca (ProNav) | rfc (random forest) | trot | crawl | amble
  rfc_data: [datasets/sim_proprio]   # labelled proprio logs the rfc method trains on
  rfc_trees: 100
  obstacles: lidar           # obstacle ranges the planner avoids: lidar (the paper's VLP-16) | stereo (Spot's
                             # RGB-D/stereo cameras; the backend's obs.extra["stereo_ranges"], else obs.ranges)

backend:
  name: pybullet             # pybullet | spot | replay (entry-point group amco.backends)
  # each backend brings its own section backend.<name> and its defaults (backends/amco_*/defaults.yaml;
  # a third-party backend registers its own): `amco backends` lists them

scenario:
  name: null                 # null: the backend's own (pybullet: scenario1; another backend: whatever it does)
  goal: null                 # [x, y] in the odometry frame; null: the scenario's own goal

episode:
  goal_tolerance_m: 0.5      # reached when the body centre is this close to the goal
  time_limit_s: null         # null: the scenario's own time_limit_s (120 s without a scenario)
  stale_observation_s: 0.5   # watchdog: no new observation for this long (wall clock) → zero velocity

run:
  root: runs                 # run directories: <root>/<command>/<timestamp>_<name>
  name: ""
  seed: 0
  threads: 1                 # torch threads of the networks while navigating (0: torch's default); 1 keeps
                             # the loop steady when the simulator or an emulator shares the cores

eval:                        # amco eval scenarios (docs/eval.md)
  methods: [amco, amco-no-reliability, amco-no-history, ganav, pronav, rfc, inbuilt]
  scenarios: [scenario1, scenario2, scenario3, scenario4]
  trials: 10                 # trial i runs seed i, the same seeds for every method
  quick_trials: 1            # --quick: a smoke test that still reaches goals: this many trials of ...
  quick_methods: [amco, ganav, inbuilt]   # ... these methods, with every scenario's own time limit, on ...
  quick_scenarios: [scenario1, scenario3] # ... soil and hidden wet sand; dusk light (≤ 5 min on 2 cores)
  track_every: 5             # episodes.jsonl keeps every 5th control step of the path (for the figures)
  confidence: 0.95           # level of the confidence intervals in results.csv and report.md
