"""Learning the primitives: the task-based learners' budget, determinism and what they record."""

import copy

import pytest

from modexp import lockstep
from modexp.failure import Failure
from modexp.primitive import learn_predefined, learn_taskbased, predefined_job, seed_for, taskbased_job


@pytest.mark.parametrize("method", ["cooperative", "single"])
def test_taskbased_learners_spend_the_stated_simulations_and_are_seeded(quadropod, method):
    settings = copy.deepcopy(quadropod.settings)
    settings["primitives"]["taskbased_learner"] = method
    learner = copy.copy(quadropod)
    learner.settings = settings
    rollouts = []
    simulate = learner.simulate
    learner.simulate = lambda x, *a, **k: rollouts.append(len(x)) or simulate(x, *a, **k)  # count what ran
    K, pso = settings["primitives"]["taskbased"], settings["pso"]
    runs = [learn_taskbased(learner, Failure(), seed_for(1, "quadropod", "none", "taskbased")) for _ in range(2)]
    result = runs[0]
    assert result["simulations"] == K * pso["particles"] * pso["iterations"] + K == sum(rollouts) / 2
    assert result["learner"] == method and len(result["primitives"]) == K
    assert len(result["history"][0]) == len(result["infeasible"]) == pso["iterations"]
    assert all(0.0 <= share <= 1.0 for share in result["infeasible"])
    history = result["history"][0]
    assert all(b >= a for a, b in zip(history, history[1:]))  # the best hull never shrinks
    assert result["hull_area"] == pytest.approx(result["history"][0][-1])  # the final rollout is the best's
    assert runs[0] == runs[1]


def test_swarms_of_a_shard_learn_what_each_learns_alone(quadropod):
    """All sets of a shard advance in one batch per iteration; results are those of one set per job."""
    sets = [Failure(), Failure.at_start([3]), Failure.at_start([2, 6])]

    def seed(f):  # a fresh SeedSequence each time: spawning children changes it
        return seed_for(1, "quadropod", f.name, "adapted")

    alone = [learn_predefined(quadropod, f, seed(f)) for f in sets] + [learn_taskbased(quadropod, f, seed(f)) for f in sets]
    jobs = [predefined_job(quadropod, f, seed(f)) for f in sets] + [taskbased_job(quadropod, f, seed(f)) for f in sets]
    together = lockstep.run(quadropod, jobs)
    assert together == alone
    assert len({r["primitives"][0]["cost"] for r in alone}) > 1  # the sets did learn different things
