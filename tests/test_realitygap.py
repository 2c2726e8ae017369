"""The reality gap of Fig. 12: the physical robot is a seeded perturbation, the experiment's table."""

import copy

import numpy as np
import pandas as pd
import pytest
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from conftest import SCHEMA
from modexp import realitygap
from modexp.config import robot_path
from modexp.primitive import Learner
from modexp.pso import PSO
from modexp.robot import load_robot

NONE = {k: 0.0 for k in ("mass", "friction", "kp", "force_limit", "delay", "control_noise", "measurement_noise")}


@pytest.fixture(scope="module")
def small(smoke_config):
    settings = copy.deepcopy(smoke_config)
    settings["reality"].update(trials=3, nominal_iterations=2, seeds=2, tau=1.0, nominal_seeds=2, ensemble=2)
    return settings


def test_a_physical_robot_is_a_seeded_draw_around_the_nominal_model(quadropod, smoke_config):
    model = quadropod.sim.model
    spread = smoke_config["reality"]["perturbation"]
    one = realitygap.perturbed(model, spread, np.random.default_rng(5))
    again = realitygap.perturbed(model, spread, np.random.default_rng(5))
    other = realitygap.perturbed(model, spread, np.random.default_rng(6))
    for name in ("body_mass", "actuator_gainprm", "actuator_forcerange", "geom_friction"):
        assert np.array_equal(getattr(one, name), getattr(again, name))
        assert not np.array_equal(getattr(one, name), getattr(model, name))
        assert not np.array_equal(getattr(one, name), getattr(other, name))
    assert (one.body_mass[1:] >= 0.5 * model.body_mass[1:]).all()
    assert np.allclose(one.actuator_biasprm[:, 1] / model.actuator_biasprm[:, 1], one.actuator_gainprm[:, 0] / model.actuator_gainprm[:, 0])
    same = realitygap.perturbed(model, NONE, np.random.default_rng(5))
    assert np.array_equal(same.body_mass, model.body_mass) and np.array_equal(same.actuator_gainprm, model.actuator_gainprm)


def test_without_perturbation_the_physical_robot_measures_what_the_simulation_does(small):
    local = realitygap.reality_settings(small)
    learner = Learner.build(load_robot(robot_path(small, "quadropod")), local)
    x = np.random.default_rng(1).uniform(*learner.bounds(), size=(3, 4 * learner.m))
    nominal = realitygap.TravelledDistance(learner).distance(x)
    physical = realitygap.TravelledDistance(learner, NONE, np.random.default_rng(2)).distance(x)
    noisy = realitygap.TravelledDistance(learner, dict(NONE, measurement_noise=0.01), np.random.default_rng(2)).distance(x)
    learner.sim.close()
    assert np.array_equal(nominal, physical) and (nominal > 0).all()
    assert not np.array_equal(nominal, noisy)


@pytest.mark.parametrize("key,value", [("nominal_seeds", 0), ("ensemble", 0), ("initialise", "random"),
                                       ("nominal_seeds", 1.5), ("trials", 0), ("update", "batch"),
                                       ("supplement", -1)])
def test_schema_refuses_bad_reality_keys_naming_them(paper_config, key, value):
    config = copy.deepcopy(paper_config)
    config["reality"][key] = value
    with pytest.raises(WorkflowError, match=key):
        validate(config, str(SCHEMA))


def test_the_simulations_best_is_the_best_personal_best_of_all_its_runs(small):
    local = realitygap.reality_settings(small)
    learner = Learner.build(load_robot(robot_path(small, "quadropod")), local)
    nominal = realitygap.TravelledDistance(learner)
    keys = [np.random.SeedSequence(k) for k in (1, 2)]
    ranked, best = realitygap.learned_in_simulation([nominal], local, keys, nominal.distance)
    alone = [realitygap.learned_in_simulation([nominal], local, [k], nominal.distance)[1] for k in keys]
    scores = nominal.distance(ranked)
    learner.sim.close()
    assert len(ranked) == 2 * small["pso"]["particles"]  # every run's personal bests
    assert best == max(alone) == scores[0] and (np.diff(scores) <= 0).all()


def test_the_physical_swarm_starts_at_one_best_or_at_the_best_personal_bests():
    ranked = np.arange(30.0).reshape(10, 3)[::-1]  # best first
    one = realitygap.start(ranked, "best", 4)
    assert np.array_equal(one, ranked[:1])
    several = realitygap.start(ranked, "personal_bests", 4)
    assert np.array_equal(several, ranked[:4])
    lo, hi = np.zeros(3), np.full(3, 30.0)
    settings = {"inertia": 0.7, "phi1": 1.5, "phi2": 1.5, "vmax": 0.2, "particles": 4}
    swarm = PSO(lo, hi, settings, np.random.default_rng(0), several)
    assert np.array_equal(swarm.ask(), several)
    swarm = PSO(lo, hi, settings, np.random.default_rng(0), one)
    assert np.array_equal(swarm.ask()[0], ranked[0]) and not np.array_equal(swarm.ask()[1], ranked[1])


@pytest.mark.parametrize("initialise", ["best", "personal_bests"])
def test_experiment_table_has_the_three_runs_per_seed_with_robot_time_and_is_seeded(small, initialise):
    small = copy.deepcopy(small)
    small["reality"]["initialise"] = initialise
    robot = load_robot(robot_path(small, "quadropod"))
    table = realitygap.experiment(robot, small)
    again = realitygap.experiment(robot, small, threads=2)
    pd.testing.assert_frame_equal(table, again)
    reality = small["reality"]
    assert len(table) == reality["seeds"] * 3 * reality["trials"]  # asynchronous: a row a trial
    assert set(table.run) == set(realitygap.RUNS) and set(table.seed) == {0, 1}
    assert (table.evaluations == table.iteration).all()
    assert (table.groupby(["seed", "run"]).evaluations.max() == reality["trials"]).all()
    assert np.allclose(table.robot_minutes, table.evaluations * (reality["tau"] + reality["reset_time"]) / 60)
    for _, run in table.groupby(["seed", "run"]):
        assert (np.diff(run.best_cm) >= 0).all()  # the best so far
    first = table[table.run.isin(["initialised", "randomised"]) & (table.iteration == 1)]
    noise_cm = 100 * reality["perturbation"]["measurement_noise"]  # each evaluation is measured anew
    assert (first.best_cm >= first.sim_best_on_robot_cm - 5 * noise_cm).all()  # the simulation's best is a particle
    sims = table.groupby("run").sim_best_in_simulation_cm.first()
    assert sims["scratch"] == sims["initialised"] != sims["randomised"]


def sphere(x):
    return np.sum((np.atleast_2d(x) - 0.3) ** 2, axis=1)


PSO_SETTINGS = {"inertia": 0.7298, "phi1": 1.49618, "phi2": 1.49618, "vmax": 0.2, "particles": 4}


def test_asynchronous_pso_scores_one_particle_a_trial_in_turn_and_moves_only_it():
    lo, hi = np.zeros(3), np.ones(3)
    start = np.array([[0.3, 0.3, 0.3], [0.9, 0.9, 0.9]])
    swarm = realitygap.AsynchronousPSO(lo, hi, PSO_SETTINGS, np.random.default_rng(0), start)
    initial = swarm.x.copy()
    asked = []
    for trial in range(8):
        x = swarm.ask()
        assert x.shape == (1, 3)
        asked.append(x[0])
        before = swarm.x.copy()
        swarm.tell(sphere(x))
        moved = np.flatnonzero((swarm.x != before).any(axis=1))
        assert set(moved) <= {trial % 4}  # only the particle just scored (it may stay on its spot)
    assert np.array_equal(np.array(asked[:4]), initial)  # the first round scores the start
    assert swarm.evaluations == len(swarm.history) == 8
    assert swarm.best_cost == pytest.approx(0.0) and np.allclose(swarm.best, 0.3)  # the seeded optimum is kept
    assert (np.diff(swarm.history) <= 0).all()
    for _ in range(200):
        swarm.tell(sphere(swarm.ask()))
    assert swarm.best_cost == pytest.approx(0.0) and ((swarm.x >= lo) & (swarm.x <= hi)).all()


def test_asynchronous_pso_finds_a_minimum_from_scratch_and_treats_nan_as_infeasible():
    lo, hi = np.zeros(2), np.ones(2)
    swarm = realitygap.AsynchronousPSO(lo, hi, PSO_SETTINGS, np.random.default_rng(1))
    swarm.tell(np.array([np.nan]))
    assert swarm.history == [np.inf]
    for _ in range(300):
        swarm.tell(sphere(swarm.ask()))
    assert swarm.best_cost < 1e-4


def test_the_physical_swarm_is_asynchronous_or_whole_synchronous_iterations(small):
    lo, hi = np.zeros(2), np.ones(2)
    settings = copy.deepcopy(small)
    settings["pso"]["particles"] = 4
    settings["reality"].update(trials=8, update="asynchronous")
    swarm, iterations = realitygap.physical_swarm(lo, hi, settings, np.random.default_rng(0), None)
    assert isinstance(swarm, realitygap.AsynchronousPSO) and iterations == 8
    settings["reality"]["update"] = "synchronous"
    swarm, iterations = realitygap.physical_swarm(lo, hi, settings, np.random.default_rng(0), None)
    assert type(swarm) is PSO and iterations == 2
    settings["reality"]["trials"] = 6
    with pytest.raises(ValueError, match="trials 6"):
        realitygap.physical_swarm(lo, hi, settings, np.random.default_rng(0), None)


def test_the_supplement_is_the_synchronous_long_run_on_the_same_robots(small):
    settings = copy.deepcopy(small)
    settings["reality"]["supplement"] = 2 * settings["pso"]["particles"]
    long = realitygap.supplement_settings(settings)
    assert long["reality"]["trials"] == 2 * settings["pso"]["particles"] and long["reality"]["update"] == "synchronous"
    assert settings["reality"]["update"] == "asynchronous"  # the study's settings are left alone
    model, learned = realitygap.simulation_bests(load_robot(robot_path(small, "quadropod")), long)
    table = realitygap.on_physical_robots(model, learned, long)
    assert (table.evaluations == table.iteration * settings["pso"]["particles"]).all()
    assert (table.groupby(["seed", "run"]).evaluations.max() == long["reality"]["trials"]).all()
    short = realitygap.on_physical_robots(model, learned, settings)
    columns = ["seed", "run", "sim_best_in_simulation_cm", "sim_best_on_robot_cm"]
    pd.testing.assert_frame_equal(table.groupby(["seed", "run"])[columns[2:]].first(),
                                  short.groupby(["seed", "run"])[columns[2:]].first())  # the same robots and bests


@pytest.mark.parametrize("per_iteration", [1, 4])
def test_fig12_draws_best_against_trials_from_either_pso(tmp_path, per_iteration):
    from modexp import figures

    rows = [{"seed": seed, "run": run, "iteration": it, "evaluations": it * per_iteration,
             "robot_minutes": it * per_iteration * 0.5, "best_cm": 10.0 + it + seed}
            for seed in (0, 1) for run in realitygap.RUNS for it in range(1, 81 // per_iteration)]
    figures.fig12_reality(pd.DataFrame(rows), tmp_path / "fig12.png")
    assert (tmp_path / "fig12.png").stat().st_size > 0 and (tmp_path / "fig12.pdf").stat().st_size > 0
