schema: autocop/adaptations@1
provenance:
  autocop: 0.1.0
  command: learn
  inputs:
  - file: options.yaml
    sha256: 53a2c4e3aa688d7230708f5730603b6360097b9ba3588269208db7b23dbb6442
  - file: driving.qtable.json
    sha256: d52208f30f6f8ac68f60a40e9901c0d0b55275c53f55513046f22f61abfed51d
  parameters:
    sim: driving
    decisions: 8000
    alpha: 0.1
    gamma: 0.6
    epsilon: 0.2
    intra_option: true
    match_options: true
    option_init: mean_return
    tolerance: 0.05
    select: best-value
    decision_cost: 1.0
    gate_rollouts: 30
    interrupt: true
  seed: 0
sim:
  sim: driving
  params:
    speed_limit: 60
    traffic: true
    spawn_probability: 0.1
    spawn_gap: 500
    spawn_cooldown: 3
    vehicle_speed: 30
    vehicle_range: 1000
    start_speed: 0
    start_lane: 0
    reward_crash: -8.0
    reward_over_limit: -6.0
    reward_too_slow: -6.0
    reward_wrong_lane: -5.0
    reward_clear: 8.0
actions: [straight, slow_down, speed_up, steer_left, steer_right]
qtable: qtable.json
selection:
  select: best-value
  decision_cost: 1.0
  gate_rollouts: 30
adaptations:
- context: Context_0_0_4
  state: [0, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
  q: -14.276698
  best_atomic_q: -15.253659
  count: 14
  path:
  - [0, 0, 4]
  - [10, 0, 4]
  - [20, 0, 4]
  - [30, 0, 4]
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_10_0_4
  state: [10, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up]
  q: -13.12783
  best_atomic_q: -14.044931
  count: 16
  path:
  - [10, 0, 4]
  - [20, 0, 4]
  - [30, 0, 4]
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_20_0_4
  state: [20, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up]
  q: -11.21305
  best_atomic_q: -11.953535
  count: 18
  path:
  - [20, 0, 4]
  - [30, 0, 4]
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_30_0_4
  state: [30, 0, 4]
  actions: [speed_up, speed_up, speed_up]
  q: -8.02175
  best_atomic_q: -8.270089
  count: 21
  path:
  - [30, 0, 4]
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_50_0_2
  state: [50, 0, 2]
  actions: [steer_left, speed_up, steer_right]
  q: -5.299093
  best_atomic_q: -5.752288
  count: 11
  path:
  - [50, 0, 2]
  - [50, 1, 1]
  - [60, 1, 4]
- context: Context_50_0_3
  state: [50, 0, 3]
  actions: [speed_up, steer_left, steer_right]
  q: 1.823921
  best_atomic_q: 1.137055
  count: 18
  path:
  - [50, 0, 3]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_50_1_2
  state: [50, 1, 2]
  actions: [speed_up, steer_right]
  q: 1.078217
  best_atomic_q: 0.804822
  count: 5
  path:
  - [50, 1, 2]
  - [60, 1, 4]
- context: Context_50_1_4
  state: [50, 1, 4]
  actions: [speed_up, steer_right]
  q: 3.287343
  best_atomic_q: 2.379541
  count: 54
  path:
  - [50, 1, 4]
  - [60, 1, 4]
- context: Context_60_0_1
  state: [60, 0, 1]
  actions: [steer_left, steer_right]
  q: 3.938834
  best_atomic_q: 2.905219
  count: 259
  path:
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_60_0_2
  state: [60, 0, 2]
  actions: [straight, steer_left, steer_right]
  q: 1.879949
  best_atomic_q: 1.161528
  count: 229
  path:
  - [60, 0, 2]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_60_1_1
  state: [60, 1, 1]
  actions: [steer_left, steer_right]
  q: 2.867638
  best_atomic_q: 2.646594
  count: 11
  path:
  - [60, 1, 1]
  - [60, 1, 4]
- context: Context_60_1_2
  state: [60, 1, 2]
  actions: [steer_right, steer_left, steer_right]
  q: 1.726464
  best_atomic_q: 1.090262
  count: 7
  path:
  - [60, 1, 2]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_70_0_1
  state: [70, 0, 1]
  actions: [steer_left, slow_down, steer_right]
  q: -5.34303
  best_atomic_q: -5.354063
  count: 7
  path:
  - [70, 0, 1]
  - [70, 1, 4]
  - [60, 1, 4]
- context: Context_70_0_2
  state: [70, 0, 2]
  actions: [slow_down, steer_left, steer_right]
  q: 1.590949
  best_atomic_q: 0.966007
  count: 5
  path:
  - [70, 0, 2]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_70_1_1
  state: [70, 1, 1]
  actions: [slow_down, steer_right]
  q: 0.222763
  best_atomic_q: -1.316623
  count: 1
  path:
  - [70, 1, 1]
  - [60, 1, 4]
- context: Context_80_0_4
  state: [80, 0, 4]
  actions: [slow_down, slow_down]
  q: 0.221554
  best_atomic_q: -0.143884
  count: 1
  path:
  - [80, 0, 4]
  - [70, 0, 4]
rejected: []
unchecked: []
