# A tiny, fast scenario for tests and CI: two dyads, the fewest trials that still include
# an analysed one, and short trials with four choices, two of them SAME (balanced scheme,
# weights 2 : 1 : 1). The robot's fit reads the HFOP SAME leaders (docs/robot.md) and needs
# two: two dyads with two SAME choices each give four, which one dyad, or one SAME choice
# each, does not reliably give (measured over seeds 1-30: 0 of 30 fail here; 6 of 30 with one
# dyad, 1 of 30 with one SAME choice). Unset keys keep their struct defaults.
#   choice_duration = 1 + 0.2 + 3 + 0.5 = 4.7 s (choice_straight + fork_transition +
#   branch_hold + merge_transition), body_duration = (25 - 4 × 4.7) / 5 = 1.24 s

seed: 1

protocol:
  dyads: 2
  trials_per_condition: 2   # training + one analysed trial per condition
  robot_alone_trials: 1

task:
  trial_duration: 25        # s
  choices_per_trial: 4      # two SAME, one ONE, one OPPO
  decision_weights: [2, 1, 1]
  decision_scheme: balanced
