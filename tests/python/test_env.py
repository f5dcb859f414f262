"""sfgm.GuideEnv and sfgm.VectorEnv: the Gymnasium API, seeding, and the CLI's trajectory_hash."""
import inspect
import json

import numpy as np
import pytest

import sfgm
from conftest import run_cli, scenario

NARROW = scenario("test_narrow.json")


def run(env, actions, seed):
    """Observations, rewards and the final info of one episode driven by actions(step)."""
    obs, info = env.reset(seed=seed)
    seen, rewards, k = [obs], [], 0
    while True:
        obs, reward, terminated, truncated, info = env.step(actions(k))
        seen.append(obs)
        rewards.append(reward)
        k += 1
        if terminated or truncated:
            return seen, rewards, info, terminated, truncated


def test_signatures_follow_gymnasium():
    init = inspect.signature(sfgm.GuideEnv.__init__).parameters
    assert list(init) == ["self", "scenario", "lrf", "max_steps", "record"]
    assert init["lrf"].kind is inspect.Parameter.KEYWORD_ONLY and init["lrf"].default == "analytic"
    assert init["max_steps"].kind is inspect.Parameter.KEYWORD_ONLY and init["max_steps"].default is None
    reset = inspect.signature(sfgm.GuideEnv.reset).parameters
    assert reset["seed"].default is None and reset["options"].default is None
    assert list(inspect.signature(sfgm.GuideEnv.step).parameters) == ["self", "action"]


def test_spaces_describe_the_observations_and_actions():
    env = sfgm.GuideEnv(NARROW)
    obs, info = env.reset(seed=3)
    space = env.observation_space
    assert list(obs) == list(space.keys()) == ["state", "features", "lrf", "partner", "robot"]
    for key, value in obs.items():
        assert isinstance(value, np.ndarray)
        assert value.dtype == space[key].dtype and value.shape == space[key].shape, key
    assert obs["lrf"].dtype == np.float32 and obs["state"].dtype == np.int64 and obs["robot"].dtype == np.float64
    assert space.contains(obs)
    assert 0 <= obs["state"][0] < sfgm.STATE_COUNT
    a = env.action_space
    assert a.shape == (12,) and a.dtype == np.int64 and (a.low == 1).all() and (a.high == 25).all()
    draws = [a.sample(np.random.default_rng(9)) for _ in range(2)]
    assert (draws[0] == draws[1]).all() and a.contains(draws[0])
    assert space.contains(space.sample(np.random.default_rng(1)))
    assert list(env.mid_levels()) == [13] * 12
    assert info["status"] == "running" and info["seed"] == 3 and info["decisions"] == 0


def test_a_step_reports_the_reward_terms_and_forces():
    env = sfgm.GuideEnv(NARROW)
    env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.mid_levels())
    terms = info["reward_terms"]
    assert reward == pytest.approx(terms["total"], abs=0)
    assert terms["total"] == pytest.approx(
        terms["r_theta"] + terms["r_kappa"] + terms["r_h"] + terms["r_partner"] + terms["r_success"]
        + terms["r_turn"] + terms["r_lag"])
    assert set(info["forces"]) >= {"F_g", "F_kappa", "F_h", "F_rho", "F_alpha", "F_beta", "F_guide"}
    assert info["decisions"] == 1 and info["status"] == "running"
    assert not terminated and not truncated and "trajectory_hash" not in info


def test_terminated_and_truncated():
    env = sfgm.GuideEnv(NARROW, max_steps=3)
    _, _, info, terminated, truncated = run(env, lambda k: env.mid_levels(), seed=2)
    assert truncated and not terminated and info["decisions"] == 3 and info["status"] == "running"
    with pytest.raises(ValueError, match="reset"):
        env.step(env.mid_levels())
    env = sfgm.GuideEnv(NARROW)
    seen, _, info, terminated, truncated = run(env, lambda k: env.mid_levels(), seed=2)
    assert terminated != truncated
    assert (info["status"] == "timeout") == truncated
    assert info["status"] in ("success", "collision", "partner_lost", "timeout")


def test_equal_seeds_give_equal_episodes():
    env = sfgm.GuideEnv(NARROW, max_steps=40)
    rng = np.random.default_rng(5)
    actions = [env.action_space.sample(rng) for _ in range(40)]
    a = run(env, actions.__getitem__, seed=11)
    b = run(env, actions.__getitem__, seed=11)
    c = run(env, actions.__getitem__, seed=12)
    assert a[1] == b[1] and a[2]["trajectory_hash"] == b[2]["trajectory_hash"]
    for x, y in zip(a[0], b[0]):
        for key in x:
            assert np.array_equal(x[key], y[key]), key
    assert c[2]["trajectory_hash"] != a[2]["trajectory_hash"]
    # Without a seed: the sequence after the last seeded reset.
    env.reset(seed=11)
    assert env.reset()[1]["seed"] == 12


@pytest.mark.parametrize("name,seed,level", [("test_narrow.json", 4, 13), ("test_indoor.json", 2, 13),
                                             ("test_narrow.json", 1, 7)])
def test_trajectory_hash_is_the_cli_s(sfgm_bin, tmp_path, name, seed, level):
    env = sfgm.GuideEnv(scenario(name))
    levels = np.full(12, level)
    _, _, info, _, _ = run(env, lambda k: levels, seed=seed)
    args = ["run", scenario(name), "--seed", str(seed), "--json"]
    if level != 13:
        params = tmp_path / "levels.json"
        params.write_text(json.dumps({"levels": {n: level for n in sfgm.parameter_names()}}))
        args += ["--params", str(params)]
    cli = json.loads(run_cli(sfgm_bin, *args))
    assert info["trajectory_hash"] == cli["trajectory_hash"]
    assert info["decisions"] + 1 == cli["frames"]  # the terminal frame


def test_a_bad_scenario_raises_with_the_located_message(tmp_path):
    with open(NARROW) as f:
        doc = json.load(f)
    doc["people"][0]["speed_mps"] = -1.0
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc, indent=2))
    with pytest.raises(sfgm.FileError) as raised:
        sfgm.GuideEnv(bad)
    message = str(raised.value)
    assert str(bad) in message and "/people/0/speed_mps" in message and "line " in message
    assert isinstance(raised.value, ValueError)
    with pytest.raises(sfgm.ScenarioError, match="<dict>.*/people/0/speed_mps"):
        sfgm.GuideEnv(doc)
    with pytest.raises(sfgm.FileError, match="nothing_here.json"):
        sfgm.GuideEnv(tmp_path / "nothing_here.json")


def test_without_recording_the_same_episode_has_no_hash():
    levels = lambda k: np.full(12, 9)
    a = run(sfgm.GuideEnv(NARROW, record=False), levels, seed=6)
    b = run(sfgm.GuideEnv(NARROW), levels, seed=6)
    assert "trajectory_hash" not in a[2] and "trajectory_hash" in b[2]
    assert a[1] == b[1] and all(np.array_equal(x["robot"], y["robot"]) for x, y in zip(a[0], b[0]))


def test_a_scenario_dict_plays_as_its_file():
    with open(NARROW) as f:
        doc = json.load(f)
    levels = lambda k: np.full(12, 13)
    a = run(sfgm.GuideEnv(doc, max_steps=20), levels, seed=3)
    b = run(sfgm.GuideEnv(NARROW, max_steps=20), levels, seed=3)
    assert a[2]["trajectory_hash"] == b[2]["trajectory_hash"]


def test_bad_actions_are_refused():
    env = sfgm.GuideEnv(NARROW)
    env.reset(seed=0)
    for action, error in [([13] * 11, ValueError), ([0] + [13] * 11, ValueError), ([13.5] * 12, ValueError),
                          (["a"] * 12, TypeError)]:
        with pytest.raises(error):
            env.step(action)
    env.step([13.0] * 12)  # whole floats are levels
    env.step(np.full(12, 25, dtype=np.int32))


def test_vector_env_matches_single_episodes_on_any_thread_count():
    scenarios = [NARROW, scenario("test_indoor.json")]
    rng = np.random.default_rng(3)
    actions = [rng.integers(1, 26, size=(3, 12)) for _ in range(12)]
    results = []
    for threads in (1, 2):
        venv = sfgm.VectorEnv(scenarios, 3, seed=20, threads=threads, max_steps=5)
        obs, _ = venv.reset()
        assert obs["lrf"].shape == (3, venv.single_observation_space["lrf"].shape[0])
        steps = [venv.step(a) for a in actions]
        results.append(steps)
    for (o1, r1, te1, tr1, i1), (o2, r2, te2, tr2, i2) in zip(*results):
        assert np.array_equal(r1, r2) and np.array_equal(i1["trajectory_hash"], i2["trajectory_hash"])
        assert all(np.array_equal(o1[k], o2[k]) for k in o1)
    # Every episode is truncated at 5 steps and reset: row 1's first episode (seed 21, indoor)
    # is GuideEnv's with the same levels.
    _, _, _, truncated, info = results[0][4]
    assert truncated.all() and info["_final_observation"].all()
    assert list(info["seed"]) == [20, 21, 22]
    single = run(sfgm.GuideEnv(scenario("test_indoor.json"), max_steps=5), lambda k: actions[k][1], seed=21)
    assert info["trajectory_hash"][1] == single[2]["trajectory_hash"]
    assert np.array_equal(info["final_observation"]["robot"][1], single[0][-1]["robot"])
    assert list(results[0][9][4]["seed"]) == [23, 24, 25]  # the second episodes: seed + i + n


def test_gymnasium_env():
    gymnasium = pytest.importorskip("gymnasium")
    env = sfgm.gymnasium_env(NARROW, max_steps=4)
    assert isinstance(env, gymnasium.Env)
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert env.observation_space.contains(obs)


def test_vector_env_results_do_not_depend_on_threads_through_auto_resets():
    # Random levels and 7-step episodes: rows end at different steps (collisions, time limit)
    # and are reset in the middle of batches that the threads share out as they come.
    rng = np.random.default_rng(11)
    actions = [rng.integers(1, 26, size=(5, 12)) for _ in range(30)]
    runs = {}
    for threads in (1, 2, 3, 5):
        venv = sfgm.VectorEnv([NARROW, scenario("test_indoor.json")], 5, seed=7, threads=threads, max_steps=7)
        assert venv.threads == threads
        first, _ = venv.reset()
        runs[threads] = [first] + [venv.step(a) for a in actions]
    ref = runs[1]
    ended = sum(int(step[4]["_final_observation"].sum()) for step in ref[1:])
    assert ended >= 15  # about one episode in 7 steps, in each of 5 rows
    for threads, steps in runs.items():
        assert all(np.array_equal(steps[0][k], ref[0][k]) for k in ref[0])
        for (o, r, te, tr, info), (o1, r1, te1, tr1, info1) in zip(steps[1:], ref[1:]):
            assert all(np.array_equal(o[k], o1[k]) for k in o1), threads
            assert np.array_equal(r, r1) and np.array_equal(te, te1) and np.array_equal(tr, tr1)
            for key in ("_final_observation", "status", "trajectory_hash", "seed"):
                assert np.array_equal(info[key], info1[key]), (threads, key)
            rows = info1["_final_observation"]
            for k in o1:
                assert np.array_equal(info["final_observation"][k][rows], info1["final_observation"][k][rows])


def test_vector_env_returns_fresh_arrays_each_step():
    venv = sfgm.VectorEnv(NARROW, 2, seed=1, threads=2)
    venv.reset()
    obs, reward, _, _, info = venv.step(np.full((2, 12), 13))
    kept = ({k: v.copy() for k, v in obs.items()}, reward.copy(), info["status"].copy())
    obs2, reward2, _, _, _ = venv.step(np.full((2, 12), 25))
    assert all(obs2[k] is not obs[k] for k in obs) and reward2 is not reward
    assert all(np.array_equal(obs[k], kept[0][k]) for k in obs)
    assert np.array_equal(reward, kept[1]) and np.array_equal(info["status"], kept[2])
    assert not np.array_equal(obs["robot"], obs2["robot"])


def test_vector_env_step_before_reset_raises():
    venv = sfgm.VectorEnv(NARROW, 2, seed=1, threads=2)
    with pytest.raises(RuntimeError, match="before reset"):
        venv.step(np.full((2, 12), 13))
    venv.reset()
    venv.step(np.full((2, 12), 13))


def test_vector_env_final_observation_is_fresh_only_when_an_episode_ended():
    venv = sfgm.VectorEnv(NARROW, 2, seed=1, threads=2, max_steps=3)
    venv.reset()
    mid = np.full((2, 12), 13)
    _, _, _, _, first = venv.step(mid)
    _, _, _, _, second = venv.step(mid)
    # Nothing ended: no row marked, the same read-only zeros both times.
    assert not first["_final_observation"].any() and not second["_final_observation"].any()
    assert first["final_observation"] is second["final_observation"]
    robot = first["final_observation"]["robot"]
    assert not robot.flags.writeable and not robot.any()
    # The third step truncates both: fresh arrays holding their last observations.
    _, _, _, truncated, third = venv.step(mid)
    assert truncated.all() and third["_final_observation"].all()
    assert third["final_observation"] is not first["final_observation"]
    assert third["final_observation"]["robot"].flags.writeable and third["final_observation"]["robot"].any()
