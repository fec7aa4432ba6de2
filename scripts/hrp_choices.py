#!/usr/bin/env python3
"""What happens in HRP choices: for each human and its hidden robot (handles 0-2 and 1-3),
who started first, how often the robot left its side under force (0.7 N held 0.2 s), and
when the human decided, by decision type and by who was informed; over `dyadsim trial`
runs of seeds 1..N. Used in docs/robot_condition.md ("Issue 14, sixth step").

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/hrp_choices.py N SCENARIO.yaml [key=value ...]
SCENARIO.yaml: a reproduce folder's scenario.resolved.yaml, which holds the fitted robot.
Rows: (decision type, human informed, robot informed, who started first, robot side
switches under force) and the count of such choices; then the human's mean decision time
(s after the robot's start when the robot started first, after the CHOICE start otherwise).
"""
import collections
from hrp_trace import hrp_choices, scenario_from_argv

seeds, sc = scenario_from_argv()
count, decided = collections.Counter(), collections.defaultdict(list)
for c, modes in hrp_choices(sc, seeds):
    t0 = c['time_s']
    for human, robot in ((0, 2), (1, 3)):
        hm = [e for e in modes if e['handle'] == human]
        rm = [e for e in modes if e['handle'] == robot]
        h_told = hm[0]['cause'] == 'choice ahead, informed'
        r_told = c['decision_type'] != 'ONE' or not h_told
        r_start = next((e['time_s'] - t0 for e in rm if e['cause'] == 'start time'), None)
        r_saw = next((e['time_s'] - t0 for e in rm if e['cause'].startswith('human initiative')), None)
        switches = sum(e['cause'].startswith('force') for e in rm)
        first = 'robot' if r_start is not None and (r_saw is None or r_start < r_saw) else 'human'
        key = (c['decision_type'], 'human informed' if h_told else 'human uninformed',
               'robot informed' if r_told else 'robot uninformed', first + ' first')
        count[key + (f'{switches} switches',)] += 1
        h_dec = next((e['time_s'] - t0 for e in hm[1:] if e['to'] in ('leading', 'following')), None)
        if h_dec is not None:
            decided[key].append(h_dec - r_start if first == 'robot' else h_dec)
for k in sorted(count):
    print(' | '.join(k), '|', count[k])
for k in sorted(decided):
    v = decided[k]
    print(' | '.join(k), '| human decides at', round(sum(v) / len(v), 3), 's, n =', len(v))
