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
inputs:
  methods:
    amco: {}
    amco-no-reliability:
      method.name: amco-no-reliability
      method.use_reliability: false
    amco-no-history:
      method.name: amco-no-history
      method.maps:
      - general
      - proprio
    ganav:
      method.name: ganav
      method.use_reliability: false
      method.maps:
      - general
      method.gait: trot
    pronav:
      method.name: pronav
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: pca
    rfc:
      method.name: rfc
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: rfc
    inbuilt:
      method.name: inbuilt
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: trot
      method.obstacles: stereo
  scenarios:
    scenario1: 7cf0c8edbca1d1c5
    scenario2: e271c91c6984618b
    scenario3: e49772d4f9cabd8f
    scenario4: 9006a1c751786e26
runs:
- started: '2026-12-24T01:54:10'
  executor: process
  workers: 2
  address: null
  to_run: 84
  skipped: 0
  software:
    commit: 03db2ea3a753
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-24T02:18:01'
  wall_s: 1430.73
  ran: 84
  errors: 0
  interrupted: false
- started: '2026-12-24T03:08:47'
  executor: process
  workers: 2
  address: null
  to_run: 84
  skipped: 84
  software:
    commit: 2cca806ef66c
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-24T03:35:19'
  wall_s: 1592.2
  ran: 84
  errors: 0
  interrupted: false
- started: '2026-12-24T03:36:23'
  executor: process
  workers: 2
  address: null
  to_run: 112
  skipped: 168
  software:
    commit: 2a18dabc337a
    modified:
    - docs/results/eval-route-run4/eval.yaml
    - docs/results/eval-route-run4/figures/scenario1.png
    - docs/results/eval-route-run4/figures/scenario2.png
    - docs/results/eval-route-run4/figures/scenario3.png
    - docs/results/eval-route-run4/figures/scenario4.png
    - docs/results/eval-route-run4/report.md
    - docs/results/eval-route-run4/results.csv
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-24T04:12:21'
  wall_s: 2157.37
  ran: 112
  errors: 0
  interrupted: false
