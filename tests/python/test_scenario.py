"""Scenario: load, default, set, update, get, keys, to_yaml; errors as the command line's."""
import math

import pytest

from conftest import SMOKE, cli


def test_default_and_load_round_trip(dyadsim):
    sc = dyadsim.Scenario.load(str(SMOKE))
    text = sc.to_yaml()
    assert dyadsim.Scenario.from_yaml(text) == sc
    assert dyadsim.Scenario.from_yaml(text).to_yaml() == text
    # The same text as the command line resolves for the file.
    assert cli("scenario", "--scenario", SMOKE).stdout == text
    assert dyadsim.Scenario.default().to_yaml() == cli("scenario").stdout
    assert sc != dyadsim.Scenario.default()


def test_set_get_keys(dyadsim):
    sc = dyadsim.Scenario.default()
    keys = sc.keys()
    assert keys[0] == "seed" and "robot.force_threshold" in keys and len(keys) == len(set(keys))
    for k in keys:
        sc.get(k)  # every key reads
    sc.set("robot.force_threshold", 0.9)
    assert sc.get("robot.force_threshold") == 0.9
    sc.set("protocol.dyads", 3)
    assert sc.get("protocol.dyads") == 3 and isinstance(sc.get("protocol.dyads"), int)
    sc.set("robot.force_opposing_only", False)
    assert sc.get("robot.force_opposing_only") is False
    sc.set("task.decision_weights", [1, 2, 3])
    assert sc.get("task.decision_weights") == [1.0, 2.0, 3.0]
    sc.set("task.decision_scheme", "independent")
    assert sc.get("task.decision_scheme") == "independent"
    sc.set("seed", 2**64 - 1)
    assert sc.get("seed") == 2**64 - 1
    # A float goes through its shortest round-trip text: bit for bit.
    sc.set("rig.object.mass", 0.1 + 0.2)
    assert sc.get("rig.object.mass") == 0.1 + 0.2
    sets = ["robot.force_threshold=0.9", "protocol.dyads=3", "robot.force_opposing_only=false",
            "task.decision_weights=[1,2,3]", "task.decision_scheme=independent", f"seed={2**64 - 1}",
            f"rig.object.mass={0.1 + 0.2!r}"]
    args = [a for s in sets for a in ("--set", s)]
    assert sc.to_yaml() == cli("scenario", *args).stdout
    copy = sc.copy()
    copy.set("protocol.dyads", 4)
    assert sc.get("protocol.dyads") == 3


def test_update_validates_once(dyadsim):
    sc = dyadsim.Scenario.default()
    sc.update({"task.trial_duration": 25, "task.choices_per_trial": 3})
    assert sc.get("task.trial_duration") == 25 and sc.get("task.choices_per_trial") == 3


def cli_message(*sets):
    r = cli("scenario", *[a for s in sets for a in ("--set", s)], check=False)
    assert r.returncode == 2
    return r.stderr


@pytest.mark.parametrize("key,value,text", [
    ("robot.force_threshold", -1, "-1"),                  # out of range
    ("robot.force_threshold", "abc", "abc"),              # not a number
    ("protocol.dyads", 1.5, "1.5"),                         # a fraction for an integer
    ("robot.force_treshold", 0.9, "0.9"),                 # unknown key, with a suggestion
    ("task.x_max", math.inf, ".inf"),
    ("task.decision_weights", [1, 2], "[1,2]"),
])
def test_bad_input_is_the_command_lines_message(dyadsim, key, value, text):
    sc = dyadsim.Scenario.default()
    before = sc.to_yaml()
    with pytest.raises(ValueError) as e:
        sc.set(key, value)
    assert isinstance(e.value, dyadsim.ScenarioError)
    message = str(e.value)
    assert key in message and text in message
    assert message in cli_message(f"{key}={text}")
    assert sc.to_yaml() == before  # a rejected set changes nothing


def test_errors_of_get_load_and_types(dyadsim, tmp_path):
    sc = dyadsim.Scenario.default()
    with pytest.raises(ValueError, match="unknown key 'robot.forc'.*force_threshold"):
        sc.get("robot.forc")
    with pytest.raises(TypeError, match="robot.force_threshold"):
        sc.set("robot.force_threshold", object())
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot:\n  hold_time: -2\n")
    with pytest.raises(ValueError) as e:
        dyadsim.Scenario.load(str(bad))
    r = cli("scenario", "--scenario", bad, check=False)
    assert r.returncode == 2 and str(e.value) in r.stderr and "robot.hold_time" in str(e.value)
    with pytest.raises(ValueError, match="no such file"):
        dyadsim.Scenario.load(str(tmp_path / "missing.yaml"))


def test_a_renamed_key_names_its_new_name(dyadsim):
    sc = dyadsim.Scenario.default()
    with pytest.raises(ValueError) as e:
        sc.set("robot.lead_s", 0.1)
    assert "robot.lead_s: renamed to robot.lead" in str(e.value)
    assert str(e.value) in cli_message("robot.lead_s=0.1")
    with pytest.raises(ValueError, match="get: robot.hold_time_s: renamed to robot.hold_time"):
        sc.get("robot.hold_time_s")
