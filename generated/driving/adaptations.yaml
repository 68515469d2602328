schema: autocop/adaptations@1
provenance:
  autocop: 0.1.0
  command: learn
  inputs:
  - file: options.yaml
    sha256: 53a2c4e3aa688d7230708f5730603b6360097b9ba3588269208db7b23dbb6442
  - file: driving.qtable.json
    sha256: b751ea26e027ddf0c247e92c4be920fec146c9ff013475a0ae4e77b797bb3718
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
  margin: 0.854898
adaptations:
- context: Context_0_0_4
  state: [0, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
  q: -12.855165
  best_atomic_q: -12.974289
  count: 14
- context: Context_10_0_4
  state: [10, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up]
  q: -11.450772
  best_atomic_q: -11.61009
  count: 16
- context: Context_10_1_4
  state: [10, 1, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
  q: -12.871443
  best_atomic_q: -12.492916
  count: 4
- context: Context_20_0_4
  state: [20, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up]
  q: -8.965889
  best_atomic_q: -9.343399
  count: 18
- context: Context_20_1_4
  state: [20, 1, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, steer_right]
  q: -11.309349
  best_atomic_q: -11.018124
  count: 10
- context: Context_30_0_4
  state: [30, 0, 4]
  actions: [speed_up, speed_up, speed_up]
  q: -4.977062
  best_atomic_q: -5.649963
  count: 21
- context: Context_30_1_4
  state: [30, 1, 4]
  actions: [speed_up, speed_up, speed_up, steer_right]
  q: -8.716998
  best_atomic_q: -8.182749
  count: 12
- context: Context_40_0_4
  state: [40, 0, 4]
  actions: [speed_up, speed_up]
  q: 1.023205
  best_atomic_q: 1.284382
  count: 30
- context: Context_40_1_4
  state: [40, 1, 4]
  actions: [speed_up, speed_up, steer_right]
  q: -4.010403
  best_atomic_q: -3.498357
  count: 20
- context: Context_50_0_3
  state: [50, 0, 3]
  actions: [speed_up, steer_left, steer_right]
  q: 2.773789
  best_atomic_q: 3.266204
  count: 18
- context: Context_50_1_2
  state: [50, 1, 2]
  actions: [speed_up, steer_right]
  q: 3.229454
  best_atomic_q: 3.848275
  count: 5
- context: Context_60_0_1
  state: [60, 0, 1]
  actions: [steer_left, steer_right]
  q: 5.556584
  best_atomic_q: 4.910006
  count: 259
- context: Context_60_0_2
  state: [60, 0, 2]
  actions: [straight, steer_left, steer_right]
  q: 3.289721
  best_atomic_q: 3.293078
  count: 229
- context: Context_60_1_2
  state: [60, 1, 2]
  actions: [steer_right, steer_left, steer_right]
  q: 3.128623
  best_atomic_q: 3.277179
  count: 7
- context: Context_70_0_2
  state: [70, 0, 2]
  actions: [slow_down, steer_left, steer_right]
  q: 2.748495
  best_atomic_q: 3.199938
  count: 5
- context: Context_70_1_1
  state: [70, 1, 1]
  actions: [slow_down, steer_right]
  q: 0.940389
  best_atomic_q: 1.592155
  count: 1
- context: Context_70_1_4
  state: [70, 1, 4]
  actions: [slow_down, steer_right]
  q: 4.612579
  best_atomic_q: 4.825491
  count: 27
- context: Context_80_0_4
  state: [80, 0, 4]
  actions: [slow_down, slow_down]
  q: 1.931106
  best_atomic_q: 2.208432
  count: 1
