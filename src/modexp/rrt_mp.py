"""RRT-MP, the paper's Algorithm 1: a random tree of full physics states grown by primitives.

Each iteration draws q_rand in the scene's bounds (or, with probability goal_bias, the
goal), takes the tree node q_near whose pivot is closest to it, applies every primitive
from q_near for tau in one batch (each replaced, with probability p_r, by random CPG
settings that the edge then keeps), drops infeasible results and adds the one closest to
q_rand that the tree does not hold yet. It stops when the pivot is within d_goal of the
goal, or fails after K_max iterations. The metric rho is the planar distance of the pivot,
in module sizes: the goal is a place on the floor, and the robot's height and joint angles
do not matter for it.

With goal_on_path the goal also counts as reached when the new edge's pivot passes through
the goal region: a robot stops there, so the plan's last primitive is cut at that step.
Primitives move 3-5 module sizes, and without the cut most failed runs of the healthy
robots are ones whose steps kept jumping over the 1-size goal region. The whole primitive
must still be feasible, as for every other edge.

Applying a primitive to a node is deterministic, so the result is cached and a node
expanded again with the same primitive is not simulated again; nor is the same edge added
to the tree twice: an iteration whose feasible results are all in the tree already adds
nothing (and still counts towards K_max: an idle iteration, `idle_iterations`).

With rrt.exhausted = skip, q_near is the nearest node that is not exhausted: one from which
every primitive has been tried to the end, each either an edge the tree holds or a rollout
that came back infeasible (Cheng and LaValle's resolution-complete RRT, ICRA 2002, for a
finite set of controls). Expanding such a node again can add only a random CPG edge (p_r),
so nearest-neighbour selection, goal-biased draws included, passes it by. What a node has
left is known only from what was tried from it; no rollout is run to learn it. Random CPG
settings do not count towards it and still replace primitives at whichever node is chosen.
When every node is exhausted, the iteration goes on as keep would: q_near is the nearest
node of all, whose random CPG edges are the only ones that can still grow the tree. With
keep, exhausted nodes are chosen like any other (the planner before the option). Either way
the random draws are the same, in the same order, whichever node is chosen, and what a node
has left does not depend on the cache (a cached rollout's result is the simulated one).

`closest` is the run's closest approach to the goal, in module sizes: the least planar
distance to the goal of the tree's pivots, and with goal_on_path of every physics step along
the tree's edges (where the goal test looks); a run reached the goal iff it is below d_goal.

An edge is infeasible when the robot turns over on it. With rrt.turned_over = pivot (the
planner before the option, and learning's test) that is the pivot's up axis below horizontal
at some step; with robot it is the robot as a whole: the mass-weighted mean over its bodies
of the axis that pointed up at rest (Backend.upright). On a random module tree the pivot can
be the end of a chain that a gait lifts and tips while the robot stays on its feet (docs/
morphology.md); the mean over bodies rather than the heaviest body, because the modules weigh
the same and no one body stands for the robot.

An s-ratio is a function of the planning budget. The draws up to iteration k do not depend
on K_max, so a run that misses the goal by K_max goes on up to k_extended and records the
iteration at which it got there (`reached_at`): one run gives the s-ratio at every budget.
Everything else of the run (success, plan, tree, simulations) is as it was at K_max, the same
as without the extension.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from . import cost, cpg, lockstep
from .failure import Failure
from .primitive import Learner


@dataclass
class Tree:
    """Nodes are full physics states; edges keep the CPG settings that produced them."""

    states: list = field(default_factory=list)
    pivots: list = field(default_factory=list)  # planar pivot position, module sizes
    parent: list = field(default_factory=list)
    primitive: list = field(default_factory=list)  # index into the primitives, -1 for a random one
    params: list = field(default_factory=list)  # x^p of the edge into the node
    duration: list = field(default_factory=list)  # s the edge's primitive runs: tau, less if cut in the goal

    def add(self, state, pivot, parent, primitive, params, duration) -> int:
        self.states.append(state)
        self.pivots.append(np.asarray(pivot, dtype=float))
        self.parent.append(parent)
        self.primitive.append(primitive)
        self.params.append(params)
        self.duration.append(duration)
        return len(self.states) - 1

    def nearest(self, point) -> int:
        return int(np.argmin(cost.distance(self.pivots, point)))

    def path(self, node: int) -> list[int]:
        nodes = []
        while node >= 0:
            nodes.append(node)
            node = self.parent[node]
        return nodes[::-1]

    def copy(self) -> "Tree":
        """The tree as it is now (the nodes are shared, never changed)."""
        return Tree(*(list(getattr(self, name)) for name in self.__dataclass_fields__))

    def to_json(self) -> dict:
        return {"pivot": np.array(self.pivots).round(4).tolist(), "parent": self.parent, "primitive": self.primitive}


@dataclass
class Result:
    success: bool
    iterations: int
    tree: Tree
    goal_node: int  # the node closest to the goal (the reached one on success)
    distance: float  # rho of that node to the goal, module sizes
    simulations: int
    cache_hits: int
    reached_at: int | None = None  # iteration the goal was reached, up to k_extended; None: not by then
    extension_simulations: int = 0  # simulations spent past K_max (on a run that missed by then)
    idle_iterations: int = 0  # iterations that added nothing to the tree
    closest: float = float("nan")  # closest approach of the tree to the goal (module sizes; see the docstring)

    @property
    def plan_nodes(self) -> list[int]:
        return self.tree.path(self.goal_node)

    def plan(self, names) -> list[dict]:
        """The primitives along the tree path, with their parameters: what a robot replays.

        Each step runs for its tau; the last one's is shorter when it was cut in the goal."""
        steps = []
        for node in self.plan_nodes[1:]:
            k = self.tree.primitive[node]
            steps.append({"primitive": names[k] if k >= 0 else "random", "tau": self.tree.duration[node],
                          "params": np.asarray(self.tree.params[node]).reshape(-1, 4).tolist(),
                          "pivot": self.tree.pivots[node].round(4).tolist()})
        return steps


def plan(learner: Learner, primitives: np.ndarray, failure: Failure, rng: np.random.Generator,
         settings: dict | None = None, start: np.ndarray | None = None) -> Result:
    """One RRT-MP run from `start` (default: the scene's start) to the scene's goal."""
    return lockstep.run(learner, [grow(learner, primitives, failure, rng, settings, start)])[0]


def grow(learner: Learner, primitives: np.ndarray, failure: Failure, rng: np.random.Generator,
         settings: dict | None = None, start: np.ndarray | None = None) -> lockstep.Job:
    """RRT-MP as a lockstep job: each iteration's primitives from q_near are one request, so
    the trees of many runs grow together, one batch of rollouts per iteration for all."""
    settings = settings or learner.settings
    rrt, scene = settings["rrt"], settings["scene"]
    size, nstep, dt = learner.size, learner.nstep, learner.sim.model.opt.timestep
    goal = np.array([scene["goal"]["x"], scene["goal"]["y"]])
    low = np.array([scene["bounds"]["x"][0], scene["bounds"]["y"][0]])
    high = np.array([scene["bounds"]["x"][1], scene["bounds"]["y"][1]])
    lo, hi = learner.bounds()
    start = learner.start if start is None else start
    cache: dict[tuple[int, int], tuple] = {}
    expanded: set[tuple[int, int]] = set()  # (node, primitive) edges already in the tree
    skip = rrt.get("exhausted", "skip") == "skip"
    turned_over = rrt.get("turned_over", "pivot")  # what "turned over" looks at: the pivot, or the robot
    # per node, the primitives tried to the end from it: an edge in the tree, or infeasible
    tried: list[set[int]] = [set()]
    exhausted: list[bool] = [not len(primitives)]
    tree = Tree()
    tree.add(start, start[1:3] / size, -1, -1, None, 0.0)
    simulations = hits = idle = 0
    closest = float(cost.distance(tree.pivots[0], goal))

    def arrival(path) -> int | None:
        """The physics step at which a pivot path (steps + 1, 2) counts as in the goal, if any."""
        inside = cost.distance(path, goal) < rrt["d_goal"]
        if not rrt["goal_on_path"]:
            return nstep if inside[-1] else None
        steps = np.flatnonzero(inside[1:])
        return int(steps[0]) + 1 if steps.size else None

    def approach(path, arrived) -> float:
        """The edge's closest approach to the goal where the goal test looks: its end, or with
        goal_on_path every step it runs (up to where it is cut in the goal)."""
        if not rrt["goal_on_path"]:
            return float(cost.distance(path[-1], goal))
        return float(np.min(cost.distance(path[1:(arrived or nstep) + 1], goal)))

    def nearest(point) -> int:
        """q_near: the nearest node, passing exhausted ones by with skip (unless all are)."""
        if skip and any(exhausted):
            open_nodes = np.flatnonzero(~np.array(exhausted))
            if open_nodes.size:
                pivots = np.array(tree.pivots)[open_nodes]
                return int(open_nodes[np.argmin(cost.distance(pivots, point))])
            # every node is exhausted: as keep, the nearest of all (only its random edges can add)
        return tree.nearest(point)

    def try_out(node, k) -> None:
        tried[node].add(k)
        exhausted[node] = len(tried[node]) == len(primitives)

    def finish(success, iterations, node=None):
        node = tree.nearest(goal) if node is None else node
        return Result(success, iterations, tree, node, float(cost.distance(tree.pivots[node], goal)),
                      simulations, hits, idle_iterations=idle, closest=closest)

    if cost.distance(tree.pivots[0], goal) < rrt["d_goal"]:
        return dataclasses.replace(finish(True, 0, 0), reached_at=0)
    k_max = rrt["k_max"]
    at_budget = None  # the run as it stood at K_max, once it missed the goal by then
    for iteration in range(1, k_extended(rrt) + 1):
        if iteration == k_max + 1:
            at_budget = dataclasses.replace(finish(False, k_max), tree=tree.copy())
        q_rand = goal if rng.random() < rrt["goal_bias"] else rng.uniform(low, high)
        near = nearest(q_rand)
        # one draw per primitive whatever the cache holds, so plans do not depend on the cache
        random_edge = rng.random(len(primitives)) < rrt["p_random"]
        random_x = cpg.random(rng, len(primitives), lo, hi)
        edges = [(-1, random_x[k]) if random_edge[k] else (k, primitives[k]) for k in range(len(primitives))]
        todo = [j for j, (k, _) in enumerate(edges) if k < 0 or not rrt["cache"] or (near, k) not in cache]
        results: dict[int, tuple] = {}  # edge -> (end state, end pivot, feasible, arrival step, approach)
        if todo:
            outcome = yield lockstep.Request(np.array([edges[j][1] for j in todo]), failure, tree.states[near])
            outcome = learner.sim.judged(outcome, learner.start, turned_over)
            simulations += len(todo)
            for row, j in enumerate(todo):
                path = outcome.pivot[row, :, :2] / size
                arrived = arrival(path)
                # the robot stops where it enters the goal region: the state at that step (a copy,
                # so the tree does not keep the batch's trajectories alive)
                end = outcome.states[row, arrived or nstep].copy()
                results[j] = (end, path[-1], bool(outcome.feasible[row]), arrived, approach(path, arrived))
                if edges[j][0] >= 0 and rrt["cache"]:
                    cache[(near, edges[j][0])] = results[j]
        for j, (k, _) in enumerate(edges):
            if j not in results:
                results[j] = cache[(near, k)]
                hits += 1
        for j, (k, _) in enumerate(edges):
            if k >= 0 and not results[j][2]:
                try_out(near, k)
        # q_new is the closest new configuration: one the tree holds already would add nothing
        feasible = [j for j in range(len(edges)) if results[j][2]
                    and not (edges[j][0] >= 0 and (near, edges[j][0]) in expanded)]
        if not feasible:
            idle += 1
            continue
        best = min(feasible, key=lambda j: cost.distance(results[j][1], q_rand))
        state, pivot, _, arrived, edge_approach = results[best]
        if arrived is not None:  # the node is where the robot stopped, in the goal
            pivot = state[1:3] / size
        node = tree.add(state, pivot, near, edges[best][0], edges[best][1], (arrived or nstep) * dt)
        expanded.add((near, edges[best][0]))
        tried.append(set())
        exhausted.append(not len(primitives))
        if edges[best][0] >= 0:
            try_out(near, edges[best][0])
        closest = min(closest, edge_approach, float(cost.distance(tree.pivots[node], goal)))
        if arrived is not None:
            if at_budget is None:
                return dataclasses.replace(finish(True, iteration, node), reached_at=iteration)
            return dataclasses.replace(at_budget, reached_at=iteration,
                                       extension_simulations=simulations - at_budget.simulations)
    if at_budget is None:  # no extension (k_extended = K_max)
        return finish(False, k_max)
    return dataclasses.replace(at_budget, extension_simulations=simulations - at_budget.simulations)


def k_extended(rrt: dict) -> int:
    """The last iteration a run that missed the goal by K_max goes on to (default 2 x K_max)."""
    return rrt.get("k_extended") or 2 * rrt["k_max"]


def blocked(points, obstacles, samples: int = 50) -> bool:
    """Whether the polyline through planar points (module sizes) enters an obstacle's box:
    the check that the goal lies behind the wall (the straight line from the start does) and
    that plans go round it (the line through their step ends does not)."""
    points = np.asarray(points, dtype=float)
    t = np.linspace(0.0, 1.0, samples)[:, None]
    line = np.concatenate([a + t * (b - a) for a, b in zip(points[:-1], points[1:])]) if len(points) > 1 else points
    for ob in obstacles:
        inside = (np.abs(line[:, 0] - ob["x"]) <= ob["length"] / 2) & (np.abs(line[:, 1] - ob["y"]) <= ob["width"] / 2)
        if inside.any():
            return True
    return False


def replay_states(learner: Learner, steps: list[dict], failure: Failure, start: np.ndarray | None = None) -> list:
    """Run a saved plan from the start, primitive after primitive; returns each step's full
    physics states (steps + 1, nstate), its start included: what a robot (or a video) replays."""
    state = learner.start if start is None else start
    dt = learner.sim.model.opt.timestep
    parts = []
    for step in steps:
        outcome = learner.simulate(np.ravel(step["params"])[None], failure, state, steps=int(round(step["tau"] / dt)))
        parts.append(outcome.states[0])
        state = outcome.end_state[0]
    return parts


def replay(learner: Learner, steps: list[dict], failure: Failure, start: np.ndarray | None = None) -> np.ndarray:
    """The final pivot (x, y) of a saved plan run from the start, in module sizes."""
    parts = replay_states(learner, steps, failure, start)
    state = parts[-1][-1] if parts else (learner.start if start is None else start)
    return state[1:3] / learner.size
