# Calibration targets for the synthetic human population (dyadsim calibrate).
# Each target is a figure of summary.json (a JSON pointer) with the paper's value; a
# deviation of one `scale` costs 1 (times `weight`). The parameters are scenario keys with
# the first step of the search. Only HFOP and ALONE trials run: the human-human findings.
targets:
  - {summary: /predictors/1C/accuracy, value: 0.9423, scale: 0.03}     # Table I
  - {summary: /predictors/1C/mean_time_s, value: 0.899, scale: 0.05}   # Table I
  - {summary: /motions_completed_at_0_9s_fraction, value: 0.05, scale: 0.05}
  - {summary: /crossing_to_completion_s/mean, value: 0.20, scale: 0.05}
  - {summary: /predictors/XT/accuracy, value: 0.8705, scale: 0.08, weight: 0.5}
  - {summary: /predictors/VM/accuracy, value: 0.8681, scale: 0.08, weight: 0.5}
  - {summary: /predictors/VT/accuracy, value: 0.8636, scale: 0.08, weight: 0.5}
  - {summary: /predictors/FM/accuracy, value: 0.8272, scale: 0.08, weight: 0.5}
  - {summary: /predictors/XM/accuracy, value: 0.7409, scale: 0.08, weight: 0.5}
  - {summary: /predictors/SRMS/accuracy, value: 0.5343, scale: 0.08, weight: 0.5}
parameters:
  - {key: humans.start_mean.mean, step: 0.08}
  - {key: humans.start_sd.mean, step: 0.03}
  - {key: humans.movement_time.mean, step: 0.08}
  - {key: humans.detect_fraction.mean, step: 0.05}
  - {key: humans.detect_force.mean, step: 0.05}
  - {key: humans.yield_force.mean, step: 0.2}
conditions: [HFOP, ALONE]
evaluations: 40
