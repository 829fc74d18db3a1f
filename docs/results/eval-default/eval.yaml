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
- started: '2026-12-13T09:54:23'
  executor: process
  workers: 2
  address: null
  to_run: 140
  skipped: 0
  finished: '2026-12-13T10:21:45'
  wall_s: 1642.15
  ran: 140
  errors: 0
  interrupted: false
- started: '2026-12-13T10:29:09'
  executor: process
  workers: 2
  address: null
  to_run: 140
  skipped: 140
  finished: '2026-12-13T10:56:36'
  wall_s: 1646.66
  ran: 140
  errors: 0
  interrupted: false
