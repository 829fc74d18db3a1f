plan:
  methods:
  - amco
  - amco-no-reliability
  - amco-no-history
  - ganav
  - pronav
  - rfc
  - inbuilt
  scenarios:
  - mech_gait
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  - 8
  - 9
  overrides: []
  config_files: []
  quick: false
  track_every: 5
  confidence: 0.95
runs:
- started: '2026-12-21T11:14:10'
  executor: process
  workers: 1
  address: null
  to_run: 70
  skipped: 0
  software:
    commit: 887f034d69f0
    modified:
    - docs/results/mechanisms/gait-2026-12-21/README.md
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T12:18:41'
  wall_s: 3870.84
  ran: 22
  errors: 0
  interrupted: true
- started: '2026-12-21T12:18:51'
  executor: process
  workers: 2
  address: null
  to_run: 48
  skipped: 22
  software:
    commit: bdd4db2fe803
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T13:05:06'
  wall_s: 2775.16
  ran: 34
  errors: 0
  interrupted: true
- started: '2026-12-21T19:25:45'
  executor: process
  workers: 2
  address: null
  to_run: 14
  skipped: 56
  software:
    commit: 2bdc4fbc3fdc
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T19:40:41'
  wall_s: 895.6
  ran: 14
  errors: 0
  interrupted: false
