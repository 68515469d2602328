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
    select: best-value
    decision_cost: 1.0
    gate_rollouts: 30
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
- context: Context_20_1_4
  state: [20, 1, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, steer_right]
  q: -12.619383
  best_atomic_q: -13.492791
  count: 10
- context: Context_30_1_4
  state: [30, 1, 4]
  actions: [speed_up, speed_up, speed_up, steer_right]
  q: -10.365638
  best_atomic_q: -11.089459
  count: 12
- context: Context_50_0_1
  state: [50, 0, 1]
  actions: [steer_left, speed_up, steer_right]
  q: -5.46573
  best_atomic_q: -5.529805
  count: 13
- context: Context_50_0_2
  state: [50, 0, 2]
  actions: [steer_left, speed_up, steer_right]
  q: -5.289001
  best_atomic_q: -5.716537
  count: 11
- context: Context_50_0_3
  state: [50, 0, 3]
  actions: [speed_up, steer_left, steer_right]
  q: 1.839951
  best_atomic_q: 1.16894
  count: 18
- context: Context_50_1_1
  state: [50, 1, 1]
  actions: [speed_up, steer_right]
  q: 2.428563
  best_atomic_q: 2.370422
  count: 17
- context: Context_50_1_2
  state: [50, 1, 2]
  actions: [speed_up, steer_right]
  q: 2.018979
  best_atomic_q: 1.510102
  count: 5
- context: Context_60_0_1
  state: [60, 0, 1]
  actions: [steer_left, steer_right]
  q: 3.677235
  best_atomic_q: 2.46238
  count: 259
- context: Context_60_0_2
  state: [60, 0, 2]
  actions: [straight, steer_left, steer_right]
  q: 1.793425
  best_atomic_q: 1.254303
  count: 229
- context: Context_60_1_2
  state: [60, 1, 2]
  actions: [steer_right, steer_left, steer_right]
  q: 1.592922
  best_atomic_q: 1.102147
  count: 7
- context: Context_70_0_1
  state: [70, 0, 1]
  actions: [steer_left, slow_down, steer_right]
  q: -5.149456
  best_atomic_q: -5.316394
  count: 7
- context: Context_70_0_2
  state: [70, 0, 2]
  actions: [slow_down, steer_left, steer_right]
  q: 1.60563
  best_atomic_q: 1.053387
  count: 5
- context: Context_70_1_4
  state: [70, 1, 4]
  actions: [slow_down, steer_right]
  q: 2.945819
  best_atomic_q: 2.398671
  count: 27
rejected:
- context: Context_0_0_4
  state: [0, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
  q: -14.196304
  best_atomic_q: -14.993884
  count: 14
  option_return:
    mean: 32.5333
    ci95: [15.298, 49.7686]
  atomic_return:
    mean: 56.9
    ci95: [47.0903, 66.7097]
  difference_return:
    mean: -24.3667
    ci95: [-36.7669, -11.9665]
- context: Context_0_1_4
  state: [0, 1, 4]
  actions: [speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
  q: -15.286667
  best_atomic_q: -15.511066
  count: 1
  option_return:
    mean: 59.4333
    ci95: [45.331, 73.5356]
  atomic_return:
    mean: 70.9333
    ci95: [60.7374, 81.1293]
  difference_return:
    mean: -11.5
    ci95: [-20.1671, -2.83294]
- context: Context_10_0_4
  state: [10, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up]
  q: -13.053235
  best_atomic_q: -13.927058
  count: 16
  option_return:
    mean: 57.3667
    ci95: [46.8919, 67.8414]
  atomic_return:
    mean: 65.7167
    ci95: [58.8887, 72.5446]
  difference_return:
    mean: -8.35
    ci95: [-14.4405, -2.25951]
- context: Context_10_1_4
  state: [10, 1, 4]
  actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
  q: -13.97163
  best_atomic_q: -14.778167
  count: 4
  option_return:
    mean: 56.2
    ci95: [41.234, 71.166]
  atomic_return:
    mean: 70.4
    ci95: [61.2054, 79.5946]
  difference_return:
    mean: -14.2
    ci95: [-26.2923, -2.10765]
- context: Context_20_0_4
  state: [20, 0, 4]
  actions: [speed_up, speed_up, speed_up, speed_up]
  q: -11.087652
  best_atomic_q: -11.916408
  count: 18
  option_return:
    mean: 71.95
    ci95: [65.1117, 78.7883]
  atomic_return:
    mean: 77.1667
    ci95: [72.5132, 81.8202]
  difference_return:
    mean: -5.21667
    ci95: [-9.01118, -1.42216]
- context: Context_30_0_4
  state: [30, 0, 4]
  actions: [speed_up, speed_up, speed_up]
  q: -7.37345
  best_atomic_q: -8.015093
  count: 21
  option_return:
    mean: 84.0542
    ci95: [79.8345, 88.2738]
  atomic_return:
    mean: 87.4292
    ci95: [84.3004, 90.5579]
  difference_return:
    mean: -3.375
    ci95: [-5.54559, -1.20441]
- context: Context_40_1_4
  state: [40, 1, 4]
  actions: [speed_up, speed_up, steer_right]
  q: -5.50898
  best_atomic_q: -5.845421
  count: 20
  option_return:
    mean: 85.0542
    ci95: [80.8345, 89.2738]
  atomic_return:
    mean: 89.6208
    ci95: [86.5722, 92.6694]
  difference_return:
    mean: -4.56667
    ci95: [-7.21262, -1.92071]
unchecked: []
