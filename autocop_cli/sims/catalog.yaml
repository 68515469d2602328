# autocop's catalog of simulators (sims/catalog.py): tuned hyperparameters, budgets that
# converge, and for Gymnasium's toy-text environments their action names, state variables and
# goals. A file given with --hyperparams has the same layout (hyperparams and budget only).

driving:
  hyperparams: {alpha: 0.1, gamma: 0.6, epsilon: 0.2, epsilon_exploit: 0.001}
  learning: {decision_cost: 1.0}  # docs/decision-cost.md
  budget:
    record: {steps: 8000}
    learn: {steps: 8000}
    evaluate: {steps: 8000}

warehouse:
  hyperparams: {alpha: 0.1, gamma: 0.6, epsilon: 0.2, epsilon_exploit: 0.001}
  learning: {decision_cost: 1.0}
  budget:
    record: {episodes: 600}
    learn: {episodes: 600}
    evaluate: {episodes: 600}

gymnasium:Taxi-v4:
  hyperparams: {alpha: 0.1, gamma: 0.99, epsilon: 0.1, epsilon_exploit: 0.001}
  learning: {decision_cost: 1.0}  # what a decision saved is worth: the return is no worse
  budget:
    record: {episodes: 5000}
    learn: {episodes: 2000}
    evaluate: {episodes: 100}
  actions: [south, north, east, west, pickup, dropoff]
  state: {names: [row, col, passenger, destination], radices: [5, 5, 5, 4]}
  goals:
    pickup: action == pickup and passenger != 4 and next.passenger == 4
    dropoff: action == dropoff and terminated

gymnasium:FrozenLake-v1:
  hyperparams: {alpha: 0.1, gamma: 0.99, epsilon: 0.1, epsilon_exploit: 0.001}
  # slippery: an option runs open-loop, so only its own runs say what it earns
  learning: {match_options: false, option_init: zero}
  budget:
    record: {episodes: 20000}
    learn: {episodes: 5000}
    evaluate: {episodes: 200}
  actions: [left, down, right, up]
  state: {names: [row, col], radices: [4, 4]}
  goals:
    goal: terminated and reward > 0

gymnasium:FrozenLake8x8-v1:
  hyperparams: {alpha: 0.1, gamma: 0.99, epsilon: 0.1, epsilon_exploit: 0.001}
  # slippery: an option runs open-loop, so only its own runs say what it earns
  learning: {match_options: false, option_init: zero}
  budget:
    record: {episodes: 50000}
    learn: {episodes: 3000}
    evaluate: {episodes: 200}
  actions: [left, down, right, up]
  state: {names: [row, col], radices: [8, 8]}
  goals:
    goal: terminated and reward > 0

gymnasium:CliffWalking-v1:
  hyperparams: {alpha: 0.1, gamma: 0.99, epsilon: 0.1, epsilon_exploit: 0.001}
  learning: {decision_cost: 1.0}
  budget:
    record: {episodes: 2000}
    learn: {episodes: 500}
    evaluate: {episodes: 100}
  actions: [up, right, down, left]
  state: {names: [row, col], radices: [4, 12]}
  goals:
    goal: terminated

gymnasium:Blackjack-v1:
  hyperparams: {alpha: 0.05, gamma: 1.0, epsilon: 0.1, epsilon_exploit: 0.001}
  # the cards are drawn at random: only an option's own runs say what it earns
  learning: {match_options: false, option_init: zero}
  budget:
    record: {episodes: 100000}
    learn: {episodes: 50000}
    evaluate: {episodes: 2000}
  actions: [stick, hit]
  state: {names: [player_sum, dealer_card, usable_ace], radices: [32, 11, 2]}
  goals:
    win: terminated and reward > 0
