"""A Python partner on the robot handles: it holds them, sees only its observation, and its
errors propagate with the tick they were raised at."""
import numpy as np
import pytest

from conftest import SMOKE


@pytest.fixture()
def short(dyadsim):
    sc = dyadsim.Scenario.load(str(SMOKE))
    sc.update({"task.trial_duration": 8, "task.choices_per_trial": 1})  # valid only together
    return sc


class Spring:
    """A spring to the path under the cursor, to the highlighted branch once forked."""

    def __init__(self, stiffness=150.0, damping=3.0):
        self.k, self.b = stiffness, damping
        self.forces, self.observations = [], []
        self.mode = "track"

    def __call__(self, obs):
        p = obs.screen.path(obs.time)
        side = obs.screen.highlight(obs.time)
        target = p.left if side == "left" else p.right if side == "right" else p.centre
        self.mode = "branch" if p.forked else "track"
        f = self.k * (target - obs.hand_position) - self.b * obs.hand_velocity
        self.forces.append(f)
        self.observations.append((obs.tick, obs.time, obs.handle, obs.hand_position, obs.handle_force))
        return f


def tracking_rms(r, h):
    s = r.samples
    target = np.where(s[f"h{h}_highlight"] == "left", s["path_left_m"],
                      np.where(s[f"h{h}_highlight"] == "right", s["path_right_m"], s["path_centre_m"]))
    return float(np.sqrt(np.mean((s[f"h{h}_cursor_m"] - target) ** 2)))


def test_a_python_partner_holds_the_robot_handle(dyadsim, short):
    spring = Spring()
    r = dyadsim.run_trial(short, "ROBOT_ALONE", seed=2, partner=spring)
    assert r.ok and r.roles == ["robot"]
    n = len(r.samples["tick"])
    assert len(spring.forces) == n  # called once a tick, 1 kHz
    assert np.array_equal(np.array(spring.forces), r.samples["h0_finger_force_N"])  # its force, as returned
    ticks = [o[0] for o in spring.observations]
    assert ticks == list(range(n)) and spring.observations[1][1] == pytest.approx(0.001)
    # The spring tracks the path; no force does not.
    idle = dyadsim.run_trial(short, "ROBOT_ALONE", seed=2, partner=lambda obs: 0.0)
    assert tracking_rms(r, 0) < 0.3 * tracking_rms(idle, 0), (tracking_rms(r, 0), tracking_rms(idle, 0))
    # Its mode changes are logged, as the paper's robot's are.
    modes = [e for e in r.events if e["kind"] == "mode"]
    assert [(e["from"], e["to"], e["cause"]) for e in modes[:2]] == [("track", "branch", None), ("branch", "track", None)]
    assert modes[0]["handle"] == 0 and modes[0]["choice"] is None


def test_every_robot_handle_of_hrp(dyadsim, short):
    handles = set()

    def partner(obs):
        handles.add(obs.handle)
        return 0.0

    r = dyadsim.run_trial(short, "HRP", seed=2, partner=partner)
    assert handles == {2, 3} and r.roles == ["human", "human", "robot", "robot"]
    assert not r.samples["h2_finger_force_N"].any() and r.samples["h0_finger_force_N"].any()
    with pytest.raises(ValueError, match="HFOP has no robot handle"):
        dyadsim.run_trial(short, "HFOP", partner=partner)


def test_errors_propagate_with_the_tick(dyadsim, short):
    def raises(obs):
        if obs.tick == 1234:
            raise KeyError("boom")
        return 0.0

    with pytest.raises(KeyError, match="boom") as e:
        dyadsim.run_trial(short, "ROBOT_ALONE", partner=raises)
    assert any("t = 1.234 s (tick 1234)" in n and "robot handle 0" in n for n in e.value.__notes__), e.value.__notes__
    with pytest.raises(ValueError, match="returned nan N at .*tick 0"):
        dyadsim.run_trial(short, "ROBOT_ALONE", partner=lambda obs: float("nan"))
    with pytest.raises(TypeError):
        dyadsim.run_trial(short, "ROBOT_ALONE", partner=lambda obs: "1 N")
    with pytest.raises(TypeError, match="expected a callable"):
        dyadsim.run_trial(short, "ROBOT_ALONE", partner=3)
    kept = []
    dyadsim.run_trial(short, "ROBOT_ALONE", partner=lambda obs: kept.append(obs) or 0.0)
    with pytest.raises(RuntimeError, match="readable only during the partner call"):
        kept[0].screen.path(0.0)


def test_reproduce_with_a_partner_factory(dyadsim):
    sc = dyadsim.Scenario.load(str(SMOKE))
    made = []

    def factory(trial, handle):
        made.append((trial["trial"], trial["condition"], handle))
        return Spring()

    two = dyadsim.reproduce(sc, jobs=2, partner=factory)
    assert sorted(made) == [("d00-t5-HRP", "HRP", 2), ("d00-t5-HRP", "HRP", 3), ("d01-t5-HRP", "HRP", 2),
                            ("d01-t5-HRP", "HRP", 3), ("robot00", "ROBOT_ALONE", 0)]
    # Proportional to dyads × choices a trial: smoke.yaml's 2 × 4 where 1 × 3 recorded 12.
    assert two.summary["robot_fit"] is None and two.summary["choices_recorded"]["HRP"] == 32
    one = dyadsim.reproduce(sc, jobs=1, partner=lambda trial, handle: Spring())
    assert one.summary == two.summary  # one Python call at a time, whatever the jobs
    paper = dyadsim.reproduce(sc, jobs=2, fit_robot=False)
    # The human trials are the same (performance, 1 - rms / rms_max over the whole sample, is not).
    for c in ("HFOP", "ALONE"):
        a, b = (r.choices["rms_m"][r.choices["condition"] == c] for r in (paper, two))
        assert len(a) and np.array_equal(a, b), c
    hrp = [r.choices["rms_m"][r.choices["condition"] == "HRP"] for r in (paper, two)]
    assert len(hrp[0]) == len(hrp[1]) and not np.array_equal(*hrp)
    with pytest.raises(ValueError, match="fit_robot"):
        dyadsim.reproduce(sc, partner=factory, fit_robot=True)

    def bad_factory(trial, handle):
        raise ZeroDivisionError("no partner")

    with pytest.raises(ZeroDivisionError) as e:
        dyadsim.reproduce(sc, jobs=2, partner=bad_factory)
    assert any("partner factory" in n for n in e.value.__notes__)
