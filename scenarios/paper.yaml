# The paper's experiment (Roche & Saint-Bauzel, "Implementation of haptic communication in
# comanipulative tasks: a statistical state machine model"). Only what the paper (or the
# HapKit design its handles follow) states is set here; every other key keeps its struct
# default, documented beside its declaration; the fully resolved scenario (to_yaml) that
# every run saves beside its results lists them all.

seed: 1  # ours: keys every random stream of the simulated experiment

protocol:
  dyads: 7                  # 14 subjects in pairs
  trials_per_condition: 2   # the first of each condition is training, the second analysed
  order_a_probability: 0.5  # order a) HRP, ALONE, HFOP or b) HFOP, ALONE, HRP, drawn at random
  robot_alone_trials: 7     # ours: the paper does not give the count

task:
  scroll_speed: 0.035     # m/s: the path scrolls down at 35 mm/s
  trial_duration: 120     # s: two-minute trials
  choices_per_trial: 16   # forks per trial
  choice_straight: 1      # s: straight centre line before each fork
  branch_hold: 3          # s: the branches run straight for 3 s
  x_max: 0.025            # m: branches 80 px (≈ 25 mm) off centre
  green_below: 0.005      # m: the cursor is green within 5 mm of the path
  red_above: 0.010        # m: orange 5-10 mm; red beyond (the paper says > 15 mm, leaving
                          #    10-15 mm open: we close the gap as red)
  decision_weights: [1, 1, 1]  # SAME, ONE, OPPO in equal shares
  decision_scheme: balanced

rig:
  handle:                 # HapKit 3 (Morimoto, Blikstein & Okamura 2014)
    handle_radius: 0.09     # m: handle length
    sector_radius: 0.074    # m
    capstan_radius: 0.005   # m
    stall_torque: 0.0167    # N·m: the HapKit motor
  object:
    mass: 0.040             # kg: "40 grams", the weight of a surgical tool
    damping: 0              # N·s/m: none
  control_dt: 0.001         # s: Xenomai real-time loop at 1 kHz

analysis:
  window: 2.0               # s from the CHOICE start; the fork is at 1 s
  initiative_fraction: 0.3  # X_TH = 30 % of the distance between the middle and a side path
  predictor_time: 0.9       # s: predictors must decide before the motion completes
  include_training: false   # the first trial of each condition is training
