# The CI regression scenario (dyadsim regress, baseline tests/baselines/regress.json): two
# dyads, so that the paper's comparisons have a sample, in 50 s trials holding two choices of
# each decision type (balanced). Small enough for CI: a replication takes about 2 s.
#   choice_duration = 4.7 s (as in smoke.yaml), body_duration = (50 - 6 × 4.7) / 7 ≈ 3.11 s

seed: 1

protocol:
  dyads: 2
  trials_per_condition: 2   # training (not simulated) + one analysed trial per condition
  robot_alone_trials: 2

task:
  trial_duration: 50        # s
  choices_per_trial: 6      # two SAME, two ONE, two OPPO
  decision_weights: [1, 1, 1]
  decision_scheme: balanced
