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
  - scenario1
  - scenario2
  - scenario3
  - scenario4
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
- started: '2026-12-21T13:55:09'
  executor: process
  workers: 2
  address: null
  to_run: 280
  skipped: 0
  software:
    commit: 3ef32faa6396
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T15:15:39'
  wall_s: 4830.16
  ran: 84
  errors: 0
  interrupted: true
- started: '2026-12-21T15:43:13'
  executor: process
  workers: 2
  address: null
  to_run: 196
  skipped: 84
  software:
    commit: 65f5a9957d54
    modified:
    - docs/eval.md
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T16:21:32'
  wall_s: 2298.89
  ran: 56
  errors: 0
  interrupted: true
- started: '2026-12-21T17:16:47'
  executor: process
  workers: 2
  address: null
  to_run: 140
  skipped: 140
  software:
    commit: 1e9d063c47c0
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T19:01:48'
  wall_s: 6300.81
  ran: 140
  errors: 0
  interrupted: false
