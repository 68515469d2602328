schema: autocop/options@1
provenance:
  autocop: 0.1.0
  command: mine
  inputs:
  - file: driving.jsonl
    sha256: 846b5953620d04a4c879a77d19bde9414a96f81b2eb92ce99eaf24ba88351708
  parameters:
    mining:
      max_len: 10
      min_len: 2
      min_count: 1
      gamma: 0.6
    hyperparams:
      alpha: 0.1
      gamma: 0.6
      epsilon: 0.2
      epsilon_exploit: 0.001
  seed: null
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
goal_states:
- [60, 0, 4]
mining:
  max_len: 10
  min_len: 2
  min_count: 1
  gamma: 0.6
states:
- state: [0, 0, 4]
  options:
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 14
    mean_return: -13.21152
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 4
    mean_return: -14.309491
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 3
    mean_return: -13.926912
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 3
    mean_return: -13.926912
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -13.839199
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, speed_up, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.842931
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, straight, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, speed_up, speed_up, speed_up, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -14.303519
  - actions: [speed_up, speed_up, speed_up, speed_up, straight, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, speed_up, speed_up, speed_up, straight, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, speed_up, speed_up, straight, straight, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.768213
  - actions: [speed_up, speed_up, speed_up, straight, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, speed_up, steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, straight, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.723423
  - actions: [speed_up, steer_right, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_right, steer_left, speed_up, straight, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, straight, speed_up, speed_up, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, straight, speed_up, speed_up, speed_up, steer_right, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, straight, speed_up, steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_left, speed_up, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_left, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_left, speed_up, straight, speed_up, speed_up, straight, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_left, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.583455
  - actions: [steer_left, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [steer_right, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [steer_right, speed_up, straight, speed_up, speed_up, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [steer_right, steer_left, speed_up, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, speed_up, steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, steer_right, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, steer_right, speed_up, straight, speed_up, speed_up, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -14.768213
- state: [0, 1, 4]
  options:
  - actions: [slow_down, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, straight, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, speed_up, straight, speed_up, straight, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, steer_left, straight, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, steer_right, steer_left, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, straight, speed_up, speed_up, straight, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, straight, speed_up, steer_left, speed_up, steer_right, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, speed_up, steer_left, straight, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_left, speed_up, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [steer_left, speed_up, straight, speed_up, steer_left, speed_up, steer_right, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.768213
  - actions: [steer_left, steer_left, speed_up, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.305759
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [straight, steer_left, steer_left, speed_up, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.768213
- state: [10, 0, 4]
  options:
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 16
    mean_return: -12.0192
  - actions: [speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 5
    mean_return: -13.849152
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -13.065331
  - actions: [speed_up, straight, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 2
    mean_return: -14.309491
  - actions: [speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, speed_up, slow_down, straight, steer_right, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [speed_up, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, speed_up, speed_up, speed_up, slow_down, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.071552
  - actions: [speed_up, speed_up, speed_up, speed_up, straight, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [speed_up, speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, speed_up, steer_left, speed_up, steer_right, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, speed_up, speed_up, steer_left, speed_up, steer_right, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [speed_up, speed_up, speed_up, steer_right, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, speed_up, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -13.839199
  - actions: [speed_up, speed_up, speed_up, straight, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, speed_up, straight, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, speed_up, straight, straight, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [speed_up, speed_up, steer_left, straight, speed_up, straight, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, speed_up, steer_right, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.842931
  - actions: [speed_up, speed_up, straight, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, steer_right, speed_up, speed_up, slow_down, speed_up, steer_left, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -14.768213
  - actions: [speed_up, steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, straight, steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, straight, steer_right]
    count: 1
    mean_return: -14.723423
  - actions: [steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_left, speed_up, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, speed_up, speed_up, speed_up, steer_right, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [steer_left, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, speed_up, steer_right, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_left, speed_up, straight, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.539039
  - actions: [steer_left, steer_right, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_right, speed_up, straight, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_right, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_right, steer_left, speed_up, speed_up, speed_up, steer_right, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [steer_right, steer_left, speed_up, straight, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_right, steer_left, steer_right, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_right, steer_right, steer_left, speed_up, speed_up, speed_up, steer_right, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.768213
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, slow_down, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, speed_up, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [straight, speed_up, speed_up, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [straight, speed_up, speed_up, speed_up, steer_right, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [straight, speed_up, steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [straight, steer_left, speed_up, steer_right, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
- state: [10, 1, 4]
  options:
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 4
    mean_return: -13.08192
  - actions: [speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 2
    mean_return: -13.849152
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.719552
  - actions: [speed_up, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, speed_up, steer_right, speed_up, straight, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, speed_up, straight, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, steer_left, speed_up, steer_right, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, steer_left, straight, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_right, speed_up, speed_up, speed_up, slow_down, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, steer_right, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, straight, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, straight, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, straight, speed_up, straight, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.231731
  - actions: [steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_left, speed_up, steer_left, straight, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_left, straight, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_right, speed_up, speed_up, steer_right, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.305759
  - actions: [steer_right, steer_left, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [straight, speed_up, speed_up, straight, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [straight, speed_up, steer_left, speed_up, steer_right, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
- state: [20, 0, 4]
  options:
  - actions: [speed_up, speed_up, speed_up, speed_up]
    count: 18
    mean_return: -10.032
  - actions: [speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 9
    mean_return: -13.08192
  - actions: [speed_up, speed_up, speed_up, speed_up, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -11.775552
  - actions: [straight, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 2
    mean_return: -13.849152
  - actions: [slow_down, speed_up, speed_up, slow_down, straight, steer_right, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.768213
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [slow_down, steer_right, speed_up, straight, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [slow_down, straight, speed_up, speed_up, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, slow_down, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [speed_up, slow_down, straight, steer_right, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, speed_up, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [speed_up, speed_up, slow_down, speed_up, steer_left, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, speed_up, speed_up, slow_down, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, speed_up, slow_down, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -11.78592
  - actions: [speed_up, speed_up, speed_up, steer_left, speed_up, straight, steer_right]
    count: 1
    mean_return: -13.719552
  - actions: [speed_up, speed_up, speed_up, steer_right, steer_left, speed_up, speed_up, steer_right, slow_down]
    count: 1
    mean_return: -14.535928
  - actions: [speed_up, speed_up, speed_up, straight, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, speed_up, speed_up, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.200213
  - actions: [speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, speed_up, steer_left, speed_up, steer_right, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [speed_up, speed_up, steer_left, speed_up, steer_right, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, speed_up, steer_right, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.071552
  - actions: [speed_up, speed_up, steer_right, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -13.065331
  - actions: [speed_up, speed_up, straight, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, speed_up, straight, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, straight, straight, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [speed_up, steer_left, straight, speed_up, straight, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_right, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.071552
  - actions: [speed_up, straight, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_left, speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, speed_up, steer_left, speed_up, speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -14.225759
  - actions: [steer_left, speed_up, straight, steer_left, steer_left, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_left, steer_right, speed_up, speed_up, steer_right, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.305759
  - actions: [steer_right, slow_down, straight, speed_up, speed_up, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_right, speed_up, speed_up, slow_down, speed_up, steer_left, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, straight, steer_right]
    count: 1
    mean_return: -14.231731
  - actions: [steer_right, steer_left, speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_right, steer_left, steer_right, speed_up, speed_up, steer_right, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.583455
  - actions: [straight, steer_right, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [straight, steer_right, speed_up, speed_up, speed_up, steer_left, speed_up, straight, steer_right]
    count: 1
    mean_return: -14.539039
  - actions: [straight, steer_right, steer_left, speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
- state: [20, 1, 4]
  options:
  - actions: [speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 10
    mean_return: -11.8032
  - actions: [steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 3
    mean_return: -13.08192
  - actions: [speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 2
    mean_return: -13.08192
  - actions: [slow_down, steer_right, speed_up, speed_up, steer_right, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.583455
  - actions: [speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -12.86592
  - actions: [speed_up, speed_up, speed_up, speed_up, steer_right, steer_left, slow_down, speed_up, straight, steer_right]
    count: 1
    mean_return: -13.652063
  - actions: [speed_up, speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, steer_left, steer_right, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, speed_up, steer_right, speed_up, straight, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [speed_up, steer_left, speed_up, speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -13.709599
  - actions: [speed_up, steer_right, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, straight, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, straight, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, straight, steer_left, speed_up, steer_right, steer_right, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, straight, steer_left, steer_left, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, speed_up, steer_right, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [steer_left, straight, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_right, speed_up, speed_up, speed_up, slow_down, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_right, speed_up, speed_up, speed_up, steer_right, steer_left, speed_up, speed_up, steer_right, slow_down]
    count: 1
    mean_return: -14.721557
  - actions: [steer_right, speed_up, speed_up, steer_right, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.842931
  - actions: [steer_right, steer_left, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_right, steer_left, speed_up, straight, steer_left, steer_left, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [straight, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [straight, speed_up, speed_up, steer_left, steer_right, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, straight, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
- state: [30, 0, 4]
  options:
  - actions: [speed_up, speed_up, speed_up]
    count: 21
    mean_return: -6.72
  - actions: [speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 10
    mean_return: -11.8032
  - actions: [speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 2
    mean_return: -9.6432
  - actions: [speed_up, speed_up, speed_up, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -9.62592
  - actions: [speed_up, steer_right, speed_up, speed_up]
    count: 2
    mean_return: -10.032
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [slow_down, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [slow_down, straight, steer_right, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, slow_down, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, slow_down, speed_up, steer_left, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, speed_up, slow_down, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, slow_down, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, speed_up, steer_left, speed_up, straight, steer_right]
    count: 1
    mean_return: -12.86592
  - actions: [speed_up, speed_up, steer_left, steer_left, straight, speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -14.227999
  - actions: [speed_up, speed_up, steer_right, steer_left, speed_up, speed_up, steer_right, slow_down]
    count: 1
    mean_return: -14.226547
  - actions: [speed_up, speed_up, straight, speed_up]
    count: 1
    mean_return: -10.032
  - actions: [speed_up, speed_up, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.333688
  - actions: [speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [speed_up, steer_left, speed_up, steer_right, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, steer_left, speed_up, steer_right, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, steer_left, steer_left, speed_up, steer_left, straight, steer_left, steer_left, steer_right, speed_up]
    count: 1
    mean_return: -14.768213
  - actions: [speed_up, steer_left, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, steer_left, straight, slow_down, straight, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [speed_up, steer_right, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -11.78592
  - actions: [speed_up, steer_right, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -11.775552
  - actions: [speed_up, straight, speed_up, straight, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, straight, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, straight, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, straight, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.813688
  - actions: [speed_up, straight, straight, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [steer_left, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_left, speed_up, steer_left, straight, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.231731
  - actions: [steer_left, steer_left, straight, speed_up, speed_up, steer_left, speed_up, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -14.704761
  - actions: [steer_left, straight, speed_up, speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -13.709599
  - actions: [steer_left, straight, speed_up, straight, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_right, speed_up, slow_down, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_right, speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -11.78592
  - actions: [steer_right, steer_left, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_right, straight, slow_down, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [straight, slow_down, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [straight, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [straight, steer_right, speed_up, slow_down, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
- state: [30, 1, 4]
  options:
  - actions: [speed_up, speed_up, speed_up, steer_right]
    count: 12
    mean_return: -9.672
  - actions: [speed_up, speed_up, straight, speed_up, steer_right]
    count: 3
    mean_return: -11.8032
  - actions: [speed_up, speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -11.415552
  - actions: [speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 2
    mean_return: -11.8032
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -11.4432
  - actions: [speed_up, speed_up, speed_up, steer_right, steer_left, slow_down, speed_up, straight, steer_right]
    count: 1
    mean_return: -12.753439
  - actions: [speed_up, speed_up, steer_left, speed_up, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -13.633152
  - actions: [speed_up, speed_up, steer_right, steer_left, straight, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -14.461279
  - actions: [speed_up, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, steer_left, steer_right, steer_left, speed_up, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_left, steer_right, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, steer_left, straight, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -13.719552
  - actions: [speed_up, steer_right, speed_up, straight, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [speed_up, steer_right, steer_right, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, straight, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_left, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_left, speed_up, speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -12.849331
  - actions: [steer_left, speed_up, speed_up, steer_right, steer_left, straight, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -14.676767
  - actions: [steer_left, speed_up, steer_right, steer_right, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, steer_left, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_left, steer_right, steer_left, speed_up, steer_left, straight, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.723423
  - actions: [steer_left, straight, speed_up, speed_up, steer_left, speed_up, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -14.507935
  - actions: [steer_right, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -10.032
  - actions: [steer_right, speed_up, straight, speed_up, straight, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [steer_right, steer_left, speed_up, steer_left, straight, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -14.539039
  - actions: [steer_right, steer_left, straight, speed_up, speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -14.225759
  - actions: [steer_right, steer_right, straight, slow_down, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_right, straight, steer_right, speed_up, slow_down, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [straight, speed_up, speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -12.849331
  - actions: [straight, speed_up, speed_up, steer_left, speed_up, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -14.179891
  - actions: [straight, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [straight, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [straight, speed_up, straight, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [straight, steer_left, speed_up, steer_right, steer_right, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [straight, steer_left, steer_left, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
- state: [40, 0, 1]
  options:
  - actions: [steer_left, slow_down, steer_right, speed_up, straight, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [straight, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.356147
- state: [40, 0, 2]
  options:
  - actions: [slow_down, speed_up, straight, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.488213
  - actions: [steer_left, steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.813688
- state: [40, 0, 3]
  options:
  - actions: [speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -9.672
- state: [40, 0, 4]
  options:
  - actions: [speed_up, speed_up]
    count: 30
    mean_return: -1.2
  - actions: [speed_up, steer_left, speed_up, steer_right]
    count: 12
    mean_return: -9.672
  - actions: [speed_up, speed_up, steer_left, steer_right]
    count: 4
    mean_return: -6.072
  - actions: [speed_up, straight, speed_up]
    count: 3
    mean_return: -6.72
  - actions: [slow_down, speed_up, speed_up, speed_up]
    count: 2
    mean_return: -10.032
  - actions: [speed_up, speed_up, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -6.0432
  - actions: [speed_up, speed_up, straight, steer_left, steer_right]
    count: 2
    mean_return: -6.0432
  - actions: [speed_up, straight, steer_left, speed_up, steer_right]
    count: 2
    mean_return: -11.8032
  - actions: [steer_left, speed_up, speed_up, steer_right]
    count: 2
    mean_return: -9.672
  - actions: [steer_left, straight, speed_up, speed_up, steer_right]
    count: 2
    mean_return: -11.8032
  - actions: [steer_right, speed_up, speed_up]
    count: 2
    mean_return: -6.72
  - actions: [steer_right, speed_up, speed_up, steer_left, steer_right]
    count: 2
    mean_return: -9.6432
  - actions: [straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 2
    mean_return: -9.62592
  - actions: [slow_down, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [slow_down, speed_up, speed_up, steer_left, steer_left, straight, speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -14.536799
  - actions: [slow_down, speed_up, steer_left, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [slow_down, steer_right, steer_left, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, slow_down, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, slow_down, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [speed_up, slow_down, steer_right, straight, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [speed_up, steer_left, speed_up, straight, steer_right]
    count: 1
    mean_return: -11.4432
  - actions: [speed_up, steer_left, steer_left, straight, speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -13.713331
  - actions: [speed_up, steer_right, steer_left, speed_up, speed_up, steer_right, slow_down]
    count: 1
    mean_return: -13.710912
  - actions: [speed_up, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.556147
  - actions: [steer_left, speed_up, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_left, speed_up, steer_right, speed_up]
    count: 1
    mean_return: -10.032
  - actions: [steer_left, speed_up, steer_right, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_left, steer_left, speed_up, steer_left, straight, steer_left, steer_left, steer_right, speed_up]
    count: 1
    mean_return: -14.613688
  - actions: [steer_left, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -10.032
  - actions: [steer_left, straight, slow_down, straight, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [steer_right, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_right, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_right, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -11.775552
  - actions: [steer_right, straight, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [straight, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [straight, slow_down, steer_right, steer_left, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.585695
  - actions: [straight, speed_up, slow_down, steer_right, straight, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [straight, speed_up, straight, speed_up]
    count: 1
    mean_return: -10.032
  - actions: [straight, speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [straight, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [straight, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [straight, steer_right, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -13.065331
  - actions: [straight, straight, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -13.21152
- state: [40, 1, 1]
  options:
  - actions: [speed_up, speed_up, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.356147
- state: [40, 1, 2]
  options:
  - actions: [speed_up, speed_up, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [steer_right, steer_left, slow_down, steer_right, speed_up, straight, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.613688
- state: [40, 1, 3]
  options:
  - actions: [speed_up, speed_up, steer_right]
    count: 1
    mean_return: -6.12
- state: [40, 1, 4]
  options:
  - actions: [speed_up, speed_up, steer_right]
    count: 20
    mean_return: -6.12
  - actions: [speed_up, straight, speed_up, steer_right]
    count: 4
    mean_return: -9.672
  - actions: [speed_up, speed_up, steer_left, steer_right]
    count: 2
    mean_return: -9.072
  - actions: [speed_up, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -9.02592
  - actions: [steer_left, speed_up, speed_up, steer_right]
    count: 2
    mean_return: -9.672
  - actions: [straight, speed_up, speed_up, steer_right]
    count: 2
    mean_return: -9.672
  - actions: [slow_down, speed_up, steer_left, steer_right, steer_left, speed_up, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [slow_down, steer_right, speed_up, straight, speed_up, straight, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [slow_down, straight, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [speed_up, speed_up, steer_right, steer_left, slow_down, speed_up, straight, steer_right]
    count: 1
    mean_return: -11.255731
  - actions: [speed_up, steer_left, speed_up, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -12.72192
  - actions: [speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [speed_up, steer_left, straight, steer_left, steer_left, steer_right, speed_up]
    count: 1
    mean_return: -13.926912
  - actions: [speed_up, steer_right, speed_up]
    count: 1
    mean_return: -6.72
  - actions: [speed_up, steer_right, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [speed_up, steer_right, steer_left, straight, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -14.102131
  - actions: [speed_up, straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_left, speed_up, steer_left, straight, steer_left, steer_left, steer_right, speed_up]
    count: 1
    mean_return: -14.356147
  - actions: [steer_left, steer_right, steer_left, speed_up, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, steer_right, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_left, straight, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -12.86592
  - actions: [steer_right, speed_up, speed_up]
    count: 1
    mean_return: -6.72
  - actions: [steer_right, speed_up, straight, speed_up]
    count: 1
    mean_return: -10.032
  - actions: [steer_right, steer_left, speed_up, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_right, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_right, steer_right, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_right, straight, slow_down, steer_right, steer_left, speed_up, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_right, straight, steer_right, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -13.839199
  - actions: [straight, slow_down, straight, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [straight, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -11.4432
  - actions: [straight, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
- state: [50, 0, 1]
  options:
  - actions: [steer_left, speed_up, steer_right]
    count: 13
    mean_return: -6.12
  - actions: [slow_down, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_left, speed_up, speed_up, steer_right, slow_down]
    count: 1
    mean_return: -11.4192
  - actions: [steer_left, speed_up, straight, steer_right]
    count: 1
    mean_return: -9.072
  - actions: [steer_left, steer_left, straight, speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -12.855552
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.926912
- state: [50, 0, 2]
  options:
  - actions: [steer_left, speed_up, steer_right]
    count: 11
    mean_return: -6.12
  - actions: [straight, steer_left, speed_up, steer_right]
    count: 4
    mean_return: -9.672
  - actions: [steer_right, steer_left, speed_up, steer_right]
    count: 2
    mean_return: -9.672
  - actions: [slow_down, steer_left, steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.488213
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.926912
  - actions: [steer_right, steer_left, speed_up, speed_up, steer_right, slow_down]
    count: 1
    mean_return: -12.85152
- state: [50, 0, 3]
  options:
  - actions: [speed_up, steer_left, steer_right]
    count: 18
    mean_return: -0.12
  - actions: [slow_down, speed_up, steer_left, speed_up, steer_right]
    count: 2
    mean_return: -11.8032
  - actions: [steer_right, steer_right, steer_left, speed_up, steer_right]
    count: 2
    mean_return: -11.8032
  - actions: [speed_up, steer_left, speed_up, slow_down, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -6.249331
- state: [50, 0, 4]
  options:
  - actions: [speed_up, steer_right, steer_left, steer_right]
    count: 11
    mean_return: -0.072
  - actions: [straight, speed_up]
    count: 9
    mean_return: -1.2
  - actions: [steer_right, speed_up]
    count: 7
    mean_return: -1.2
  - actions: [slow_down, speed_up, speed_up]
    count: 6
    mean_return: -6.72
  - actions: [steer_left, speed_up, steer_right]
    count: 3
    mean_return: -6.12
  - actions: [speed_up, straight, steer_left, steer_right]
    count: 2
    mean_return: -0.072
  - actions: [slow_down, steer_right, speed_up, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -11.78592
  - actions: [slow_down, steer_right, straight, steer_left, straight, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [speed_up, slow_down, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -5.8032
  - actions: [speed_up, steer_right, steer_left, steer_left, straight, steer_right]
    count: 1
    mean_return: -2.90592
  - actions: [steer_left, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_left, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -9.02592
  - actions: [steer_left, straight, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -12.50592
  - actions: [steer_right, slow_down, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_right, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -6.072
  - actions: [steer_right, speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -6.0432
- state: [50, 1, 1]
  options:
  - actions: [speed_up, steer_right]
    count: 17
    mean_return: -0.2
  - actions: [straight, speed_up, steer_right]
    count: 2
    mean_return: -6.12
  - actions: [slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [steer_left, speed_up, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -11.2032
  - actions: [steer_left, speed_up, steer_right]
    count: 1
    mean_return: -6.12
- state: [50, 1, 2]
  options:
  - actions: [speed_up, steer_right]
    count: 5
    mean_return: -0.2
  - actions: [slow_down, steer_right, steer_left, slow_down, steer_right, speed_up, straight, speed_up, straight, speed_up]
    count: 1
    mean_return: -14.768213
  - actions: [speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -8.072
  - actions: [steer_left, straight, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [straight, speed_up, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [straight, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -9.672
- state: [50, 1, 3]
  options:
  - actions: [slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [slow_down, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [speed_up, steer_left, speed_up, slow_down, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -12.033152
  - actions: [speed_up, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -8.072
  - actions: [speed_up, steer_left, steer_right]
    count: 1
    mean_return: -5.12
  - actions: [steer_left, speed_up, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [steer_right, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [straight, speed_up, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [straight, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -10.8432
- state: [50, 1, 4]
  options:
  - actions: [speed_up, steer_right]
    count: 54
    mean_return: -0.2
  - actions: [speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 4
    mean_return: -5.0432
  - actions: [speed_up, steer_left, steer_right]
    count: 2
    mean_return: -5.12
  - actions: [speed_up, straight, steer_right]
    count: 2
    mean_return: -5.12
  - actions: [steer_right, speed_up]
    count: 2
    mean_return: -1.2
  - actions: [straight, speed_up, steer_right]
    count: 2
    mean_return: -6.12
  - actions: [slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [slow_down, steer_right, straight, steer_right, straight, speed_up, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -14.303519
  - actions: [speed_up, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -8.672
  - actions: [speed_up, speed_up, steer_right, slow_down]
    count: 1
    mean_return: -9.032
  - actions: [speed_up, steer_right, steer_left, slow_down, speed_up, straight, steer_right]
    count: 1
    mean_return: -8.759552
  - actions: [speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -5.072
  - actions: [steer_left, steer_left, steer_right, speed_up]
    count: 1
    mean_return: -10.032
  - actions: [steer_left, steer_right, speed_up]
    count: 1
    mean_return: -6.72
  - actions: [steer_left, straight, speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -11.42592
  - actions: [steer_left, straight, steer_left, steer_left, steer_right, speed_up]
    count: 1
    mean_return: -13.21152
  - actions: [steer_right, steer_left, straight, speed_up, straight, steer_left, steer_right]
    count: 1
    mean_return: -13.503552
  - actions: [straight, speed_up, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -9.0432
  - actions: [straight, steer_left, steer_left, steer_right, speed_up]
    count: 1
    mean_return: -12.0192
  - actions: [straight, straight, speed_up, steer_right]
    count: 1
    mean_return: -9.672
- state: [60, 0, 1]
  options:
  - actions: [steer_left, steer_right]
    count: 259
    mean_return: -0.2
  - actions: [steer_left, steer_left, steer_right]
    count: 9
    mean_return: -5.12
  - actions: [steer_left, slow_down, speed_up, steer_right]
    count: 7
    mean_return: -8.672
  - actions: [steer_left, straight, steer_right]
    count: 4
    mean_return: -5.12
  - actions: [steer_left, speed_up, slow_down, steer_right]
    count: 3
    mean_return: -8.672
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 2
    mean_return: -15.926912
  - actions: [steer_left, speed_up, slow_down, steer_left, steer_right]
    count: 2
    mean_return: -10.4432
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 2
    mean_return: -15.926912
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -16.303519
  - actions: [slow_down, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.356147
  - actions: [slow_down, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.613688
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -16.585695
  - actions: [slow_down, steer_left, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -16.751417
  - actions: [slow_down, steer_left, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, straight, speed_up]
    count: 1
    mean_return: -16.768213
  - actions: [speed_up, speed_up, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.613688
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -16.585695
  - actions: [speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right, speed_up]
    count: 1
    mean_return: -16.613688
  - actions: [speed_up, speed_up, speed_up, straight, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -16.751417
  - actions: [speed_up, speed_up, steer_left, speed_up, speed_up, speed_up, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -16.751417
  - actions: [steer_left, slow_down, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -12.08192
  - actions: [steer_left, slow_down, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -10.4432
  - actions: [steer_left, slow_down, speed_up, straight, steer_right]
    count: 1
    mean_return: -10.4432
  - actions: [steer_left, slow_down, straight, straight, speed_up, steer_right]
    count: 1
    mean_return: -12.08192
  - actions: [steer_left, speed_up, slow_down, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -10.415552
  - actions: [steer_left, speed_up, slow_down, straight, steer_right]
    count: 1
    mean_return: -10.4432
  - actions: [steer_left, speed_up, speed_up, steer_right, speed_up, slow_down, slow_down]
    count: 1
    mean_return: -12.926912
  - actions: [steer_left, speed_up, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -10.8032
  - actions: [steer_left, speed_up, steer_right, steer_left, slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -13.102131
  - actions: [steer_left, speed_up, steer_right, straight, slow_down]
    count: 1
    mean_return: -11.0192
  - actions: [steer_left, steer_left, straight, steer_right]
    count: 1
    mean_return: -8.072
  - actions: [steer_left, steer_left, straight, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -9.815552
  - actions: [steer_left, straight, straight, steer_right]
    count: 1
    mean_return: -8.072
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.613688
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, straight, steer_left, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -16.751417
  - actions: [steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.356147
  - actions: [straight, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.356147
  - actions: [straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.926912
  - actions: [straight, steer_right, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.613688
- state: [60, 0, 2]
  options:
  - actions: [steer_right, steer_left, steer_right]
    count: 223
    mean_return: -0.12
  - actions: [steer_left, steer_left, steer_right]
    count: 9
    mean_return: -5.12
  - actions: [steer_right, steer_left, steer_left, steer_right]
    count: 8
    mean_return: -3.072
  - actions: [slow_down, steer_left, speed_up, steer_right]
    count: 6
    mean_return: -9.672
  - actions: [steer_right, steer_left, slow_down, speed_up, steer_right]
    count: 6
    mean_return: -5.2032
  - actions: [straight, steer_left, steer_right]
    count: 6
    mean_return: -0.12
  - actions: [speed_up, steer_left, slow_down, steer_right]
    count: 5
    mean_return: -9.672
  - actions: [steer_right, steer_left, straight, steer_right]
    count: 4
    mean_return: -3.072
  - actions: [steer_left, speed_up, slow_down, steer_right]
    count: 3
    mean_return: -8.672
  - actions: [slow_down, straight, steer_left, speed_up, steer_right]
    count: 2
    mean_return: -11.8032
  - actions: [speed_up, steer_left, slow_down, slow_down, speed_up, steer_right]
    count: 2
    mean_return: -12.72192
  - actions: [steer_right, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 2
    mean_return: -9.556147
  - actions: [steer_right, steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 2
    mean_return: -9.556147
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.556147
  - actions: [speed_up, steer_left, steer_right, slow_down]
    count: 1
    mean_return: -10.032
  - actions: [speed_up, steer_right, speed_up, speed_up, speed_up, straight, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -15.968213
  - actions: [steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -8.672
  - actions: [steer_left, steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -10.2032
  - actions: [steer_left, steer_left, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -9.8432
  - actions: [steer_right, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -9.951417
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -9.951417
  - actions: [steer_right, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right, speed_up]
    count: 1
    mean_return: -9.968213
  - actions: [steer_right, steer_left, slow_down, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -7.249152
  - actions: [steer_right, steer_left, slow_down, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -6.26592
  - actions: [steer_right, steer_left, slow_down, straight, straight, speed_up, steer_right]
    count: 1
    mean_return: -7.249152
  - actions: [steer_right, steer_left, speed_up, slow_down, steer_left, steer_right]
    count: 1
    mean_return: -6.26592
  - actions: [steer_right, steer_left, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -5.2032
  - actions: [steer_right, steer_left, speed_up, slow_down, straight, steer_right]
    count: 1
    mean_return: -6.26592
  - actions: [steer_right, steer_left, speed_up, speed_up, steer_right, speed_up, slow_down, slow_down]
    count: 1
    mean_return: -7.756147
  - actions: [steer_right, steer_left, speed_up, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -6.48192
  - actions: [steer_right, steer_left, speed_up, steer_right, steer_left, slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -7.861279
  - actions: [steer_right, steer_left, speed_up, steer_right, straight, slow_down]
    count: 1
    mean_return: -6.61152
  - actions: [steer_right, steer_left, steer_left, straight, steer_right]
    count: 1
    mean_return: -4.8432
  - actions: [steer_right, steer_left, steer_left, straight, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -5.889331
  - actions: [steer_right, steer_left, straight, straight, steer_right]
    count: 1
    mean_return: -4.8432
  - actions: [steer_right, steer_right, speed_up, speed_up, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.968213
  - actions: [steer_right, straight, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.813688
  - actions: [straight, slow_down, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.968213
  - actions: [straight, steer_left, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -5.2032
  - actions: [straight, steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.813688
  - actions: [straight, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.556147
- state: [60, 1, 1]
  options:
  - actions: [steer_left, steer_right]
    count: 11
    mean_return: -0.2
  - actions: [speed_up, slow_down, steer_right]
    count: 3
    mean_return: -6.12
  - actions: [slow_down, speed_up, steer_right]
    count: 2
    mean_return: -6.12
  - actions: [steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -8.672
  - actions: [steer_left, speed_up, slow_down, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -11.72192
  - actions: [steer_left, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -8.072
  - actions: [steer_left, steer_left, steer_right]
    count: 1
    mean_return: -5.12
- state: [60, 1, 2]
  options:
  - actions: [steer_right, steer_left, steer_right]
    count: 7
    mean_return: -0.12
  - actions: [slow_down, steer_left, straight, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_left, steer_left, steer_right]
    count: 1
    mean_return: -5.12
  - actions: [steer_right, steer_left, slow_down, speed_up, straight, steer_right]
    count: 1
    mean_return: -6.26592
  - actions: [steer_right, steer_left, speed_up, slow_down, steer_left, steer_right]
    count: 1
    mean_return: -6.26592
  - actions: [steer_right, steer_left, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -5.2032
- state: [60, 1, 4]
  options:
  - actions: [steer_left, steer_right]
    count: 25
    mean_return: -0.2
  - actions: [slow_down, speed_up, steer_right]
    count: 16
    mean_return: -6.12
  - actions: [steer_right, steer_right, steer_left, steer_right]
    count: 14
    mean_return: -0.072
  - actions: [straight, steer_right]
    count: 13
    mean_return: -0.2
  - actions: [speed_up, slow_down, steer_right]
    count: 11
    mean_return: -6.12
  - actions: [speed_up, slow_down, steer_left, steer_right]
    count: 3
    mean_return: -9.072
  - actions: [slow_down, slow_down, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [slow_down, slow_down, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [slow_down, speed_up, steer_left, speed_up, slow_down, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -13.219891
  - actions: [slow_down, speed_up, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -10.8432
  - actions: [slow_down, speed_up, steer_left, steer_right]
    count: 1
    mean_return: -9.072
  - actions: [slow_down, speed_up, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -9.02592
  - actions: [slow_down, speed_up, straight, steer_right]
    count: 1
    mean_return: -9.072
  - actions: [slow_down, straight, straight, speed_up, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [speed_up, slow_down, slow_down, slow_down, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -13.709491
  - actions: [speed_up, slow_down, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -11.2032
  - actions: [speed_up, slow_down, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -9.02592
  - actions: [speed_up, slow_down, straight, steer_right]
    count: 1
    mean_return: -9.072
  - actions: [speed_up, speed_up, steer_right, speed_up, slow_down, slow_down]
    count: 1
    mean_return: -13.21152
  - actions: [speed_up, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [speed_up, steer_right, slow_down]
    count: 1
    mean_return: -6.72
  - actions: [speed_up, steer_right, steer_left, slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -13.503552
  - actions: [speed_up, steer_right, straight, slow_down]
    count: 1
    mean_return: -10.032
  - actions: [steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -8.672
  - actions: [steer_left, steer_left, steer_right]
    count: 1
    mean_return: -5.12
  - actions: [steer_left, straight, steer_right]
    count: 1
    mean_return: -5.12
  - actions: [steer_left, straight, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -8.02592
  - actions: [steer_right, speed_up, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -5.8032
  - actions: [steer_right, steer_right, steer_left, speed_up, steer_right, steer_left, slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -4.716767
  - actions: [steer_right, steer_right, steer_left, straight, steer_right]
    count: 1
    mean_return: -1.8432
  - actions: [steer_right, steer_right, steer_left, straight, straight, steer_right]
    count: 1
    mean_return: -2.90592
  - actions: [steer_right, straight, steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -5.888213
  - actions: [straight, slow_down, speed_up, steer_left, speed_up, slow_down, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -12.931935
  - actions: [straight, steer_left, steer_right]
    count: 1
    mean_return: -5.12
  - actions: [straight, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -5.0432
  - actions: [straight, straight, steer_right]
    count: 1
    mean_return: -5.12
- state: [70, 0, 1]
  options:
  - actions: [steer_left, slow_down, steer_right]
    count: 7
    mean_return: -6.12
  - actions: [steer_left, slow_down, slow_down, speed_up, steer_right]
    count: 2
    mean_return: -11.2032
  - actions: [slow_down, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, steer_left, speed_up, steer_right]
    count: 1
    mean_return: -16.751417
  - actions: [steer_left, steer_right, slow_down]
    count: 1
    mean_return: -6.72
  - actions: [steer_right, speed_up, speed_up, speed_up, straight, speed_up, steer_right, speed_up, speed_up]
    count: 1
    mean_return: -16.613688
- state: [70, 0, 2]
  options:
  - actions: [slow_down, steer_left, steer_right]
    count: 5
    mean_return: -0.12
  - actions: [slow_down, slow_down, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.813688
  - actions: [slow_down, speed_up, speed_up, speed_up, speed_up, slow_down, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.968213
  - actions: [slow_down, steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -5.2032
  - actions: [slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -3.072
  - actions: [slow_down, straight, steer_right, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -9.968213
  - actions: [steer_left, speed_up, steer_left, straight, steer_left, slow_down, slow_down, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -14.704761
  - actions: [steer_left, straight, slow_down, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [steer_right, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [straight, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -9.672
- state: [70, 0, 4]
  options:
  - actions: [slow_down, steer_right, steer_left, steer_right]
    count: 9
    mean_return: -0.072
  - actions: [steer_right, slow_down]
    count: 4
    mean_return: -1.2
  - actions: [straight, slow_down]
    count: 3
    mean_return: -1.2
  - actions: [steer_left, slow_down, steer_right]
    count: 2
    mean_return: -6.12
  - actions: [slow_down, steer_right, steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -3.12192
  - actions: [slow_down, straight, steer_left, steer_right]
    count: 1
    mean_return: -0.072
  - actions: [speed_up, slow_down, steer_right, slow_down, steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -12.883891
  - actions: [speed_up, steer_left, speed_up, slow_down, straight, slow_down, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [speed_up, steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -15.813688
  - actions: [steer_left, slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -10.8432
  - actions: [steer_left, slow_down, steer_left, steer_right]
    count: 1
    mean_return: -9.072
  - actions: [steer_left, slow_down, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -9.0432
  - actions: [steer_left, slow_down, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -9.02592
  - actions: [steer_left, steer_left, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [steer_right, slow_down, slow_down, slow_down, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -11.888213
  - actions: [steer_right, slow_down, steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -9.12192
  - actions: [steer_right, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [steer_right, steer_left, slow_down, steer_right, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -11.415552
  - actions: [straight, steer_left, slow_down, steer_left, steer_right]
    count: 1
    mean_return: -11.4432
- state: [70, 1, 1]
  options:
  - actions: [slow_down, steer_right]
    count: 1
    mean_return: -0.2
  - actions: [speed_up, steer_left, straight, steer_left, slow_down, slow_down, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -14.507935
  - actions: [steer_left, slow_down, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [steer_right, steer_left, steer_left, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up, steer_right]
    count: 1
    mean_return: -16.751417
  - actions: [straight, slow_down, steer_right]
    count: 1
    mean_return: -6.12
- state: [70, 1, 2]
  options:
  - actions: [slow_down, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -8.672
  - actions: [speed_up, straight, steer_left, speed_up, steer_right, steer_left, steer_left, slow_down, slow_down, steer_right]
    count: 1
    mean_return: -14.751417
  - actions: [steer_left, steer_left, slow_down, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [straight, slow_down, steer_right]
    count: 1
    mean_return: -6.12
- state: [70, 1, 4]
  options:
  - actions: [slow_down, steer_right]
    count: 27
    mean_return: -0.2
  - actions: [slow_down, steer_left, steer_right]
    count: 4
    mean_return: -5.12
  - actions: [slow_down, slow_down, speed_up, steer_right]
    count: 2
    mean_return: -8.672
  - actions: [slow_down, steer_right, steer_right, steer_left, steer_right]
    count: 2
    mean_return: -5.0432
  - actions: [steer_right, slow_down]
    count: 2
    mean_return: -1.2
  - actions: [slow_down, slow_down, slow_down, speed_up, straight, speed_up, steer_right]
    count: 1
    mean_return: -12.849152
  - actions: [slow_down, speed_up, slow_down, steer_right]
    count: 1
    mean_return: -8.672
  - actions: [slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -8.072
  - actions: [slow_down, steer_right, steer_left, steer_right]
    count: 1
    mean_return: -5.072
  - actions: [slow_down, straight, steer_right]
    count: 1
    mean_return: -5.12
  - actions: [speed_up, steer_right, speed_up, slow_down, slow_down]
    count: 1
    mean_return: -12.0192
  - actions: [steer_left, slow_down, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [steer_right, steer_left, slow_down, steer_left, steer_left, steer_right]
    count: 1
    mean_return: -12.50592
  - actions: [steer_right, straight, slow_down]
    count: 1
    mean_return: -6.72
- state: [80, 0, 1]
  options:
  - actions: [steer_right, straight, speed_up, speed_up, speed_up, speed_up, speed_up, speed_up]
    count: 1
    mean_return: -16.356147
- state: [80, 0, 4]
  options:
  - actions: [slow_down, slow_down]
    count: 1
    mean_return: -1.2
  - actions: [slow_down, steer_right, slow_down, steer_left, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -11.473152
  - actions: [speed_up, slow_down, slow_down]
    count: 1
    mean_return: -6.72
  - actions: [steer_left, speed_up, slow_down, straight, slow_down, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [steer_left, steer_left, slow_down, slow_down, steer_right]
    count: 1
    mean_return: -11.8032
- state: [80, 1, 4]
  options:
  - actions: [slow_down, slow_down, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -11.2032
  - actions: [slow_down, slow_down, steer_right]
    count: 1
    mean_return: -6.12
  - actions: [slow_down, straight, slow_down, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [speed_up, slow_down, straight, slow_down, steer_right]
    count: 1
    mean_return: -11.8032
  - actions: [speed_up, steer_right, steer_left, steer_left, slow_down, slow_down, steer_right]
    count: 1
    mean_return: -13.849152
  - actions: [steer_left, slow_down, slow_down, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -12.72192
  - actions: [steer_left, slow_down, slow_down, steer_right]
    count: 1
    mean_return: -9.672
  - actions: [steer_left, speed_up, steer_right, steer_left, steer_left, slow_down, slow_down, steer_right]
    count: 1
    mean_return: -14.309491
  - actions: [steer_left, straight, steer_left, slow_down, slow_down, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -14.179891
  - actions: [steer_right, speed_up, slow_down, slow_down]
    count: 1
    mean_return: -10.032
  - actions: [steer_right, steer_left, steer_left, slow_down, slow_down, steer_right]
    count: 1
    mean_return: -13.08192
  - actions: [straight, steer_left, slow_down, slow_down, slow_down, speed_up, steer_right]
    count: 1
    mean_return: -13.633152
  - actions: [straight, steer_left, speed_up, steer_right, steer_left, steer_left, slow_down, slow_down, steer_right]
    count: 1
    mean_return: -14.585695
