# A tiny, fast scenario for tests and CI: one dyad, the fewest trials that still include
# an analysed one, and short trials in which each decision type occurs exactly once
# (balanced scheme, 3 choices, equal weights). Unset keys keep their struct defaults.
#   choice_duration = 1 + 0.2 + 3 + 0.5 = 4.7 s (choice_straight + fork_transition +
#   branch_hold + merge_transition), body_duration = (25 - 3 × 4.7) / 4 = 2.725 s

seed: 1

protocol:
  dyads: 1
  trials_per_condition: 2   # training + one analysed trial per condition
  robot_alone_trials: 1

task:
  trial_duration: 25        # s
  choices_per_trial: 3      # one SAME, one ONE, one OPPO
  decision_weights: [1, 1, 1]
  decision_scheme: balanced
