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
    select: tolerance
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
  select: tolerance
  tolerance: 0.05
  margin: 0.81229
adaptations:
- context: Context_0_0_4
  state: [0, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
  q: -13.102109
  best_atomic_q: -13.028236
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
  q: -11.836848
  best_atomic_q: -11.713759
  count: 16
  path:
  - [10, 0, 4]
  - [20, 0, 4]
  - [30, 0, 4]
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_10_1_4
  state: [10, 1, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
  q: -13.005503
  best_atomic_q: -12.43863
  count: 4
  path:
  - [10, 1, 4]
  - [20, 1, 4]
  - [30, 1, 4]
  - [40, 1, 4]
  - [50, 1, 4]
  - [60, 1, 4]
- context: Context_20_0_4
  state: [20, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up]
  q: -9.757725
  best_atomic_q: -9.427555
  count: 18
  path:
  - [20, 0, 4]
  - [30, 0, 4]
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_20_1_4
  state: [20, 1, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, steer_right]
  q: -11.675839
  best_atomic_q: -11.087642
  count: 10
  path:
  - [20, 1, 4]
  - [30, 1, 4]
  - [40, 1, 4]
  - [50, 1, 4]
  - [60, 1, 4]
- context: Context_30_0_4
  state: [30, 0, 4]
  actions: [speed_up, speed_up, speed_up]
  q: -6.095681
  best_atomic_q: -5.528501
  count: 21
  path:
  - [30, 0, 4]
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_40_0_4
  state: [40, 0, 4]
  actions: [speed_up, speed_up]
  q: 0.645425
  best_atomic_q: 1.171376
  count: 30
  path:
  - [40, 0, 4]
  - [50, 0, 4]
- context: Context_50_0_3
  state: [50, 0, 3]
  actions: [speed_up, steer_left, steer_right]
  q: 3.15258
  best_atomic_q: 3.195591
  count: 18
  path:
  - [50, 0, 3]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_50_1_4
  state: [50, 1, 4]
  actions: [speed_up, steer_right]
  q: 4.678117
  best_atomic_q: 4.820942
  count: 54
  path:
  - [50, 1, 4]
  - [60, 1, 4]
- context: Context_60_0_1
  state: [60, 0, 1]
  actions: [steer_left, steer_right]
  q: 5.545732
  best_atomic_q: 4.351904
  count: 259
  path:
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_60_0_2
  state: [60, 0, 2]
  actions: [straight, steer_left, steer_right]
  q: 3.327093
  best_atomic_q: 3.234266
  count: 229
  path:
  - [60, 0, 2]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_60_1_1
  state: [60, 1, 1]
  actions: [steer_left, steer_right]
  q: 4.361901
  best_atomic_q: 4.804747
  count: 11
  path:
  - [60, 1, 1]
  - [60, 1, 4]
- context: Context_60_1_2
  state: [60, 1, 2]
  actions: [steer_right, steer_left, steer_right]
  q: 2.80503
  best_atomic_q: 3.124278
  count: 7
  path:
  - [60, 1, 2]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_70_0_2
  state: [70, 0, 2]
  actions: [slow_down, steer_left, steer_right]
  q: 3.02702
  best_atomic_q: 3.130396
  count: 5
  path:
  - [70, 0, 2]
  - [60, 0, 1]
  - [60, 1, 4]
- context: Context_70_1_4
  state: [70, 1, 4]
  actions: [slow_down, steer_right]
  q: 4.453297
  best_atomic_q: 4.68344
  count: 27
  path:
  - [70, 1, 4]
  - [60, 1, 4]
