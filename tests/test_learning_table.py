"""scripts/learning_table.py on a fake store: a row per primitives file (not the executed ones),
the first iteration with every swarm's best feasible, the median swarm's convergence, and one clear error on an empty store."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "learning_table.py"


def primitive(cost, feasible=True, chained=None):
    return {"cost": cost, "feasible": feasible, **({} if chained is None else {"chained_cost": chained})}


def store(tmp_path: Path) -> Path:
    files = {
        "aaaa/primitives/rand01/predefined.json": {"kind": "predefined", "failure": "none", "simulations": 8004,
                                                    "history": [[1.0, 2.0]] * 3 + [[1.9, 2.0]], "infeasible": [0.5, 0.25],
                                                    "seed": {"study": 2016, "spawn_key": [1, 2]},
                                                    "primitives": [primitive(2.0)] * 4},
        "bbbb/primitives/rand01/taskbased/none.json": {
            "kind": "taskbased", "failure": "none", "start": "chained", "simulations": 1012, "hull_area": None,
            "history": [[None, None, 3.0], [1.0, 1.9, 2.0], [-1.0, -0.5, -0.2]], "infeasible": [0.9, 0.8, 0.7],
            "primitives": [primitive(None, False, None), primitive(None, True, None)]},
        "bbbb/primitives/rand01/executed/r/none.json": {"kind": "executed"},  # not a learning's file
    }
    for name, content in files.items():
        path = tmp_path / "work/results/store" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(content))
    return tmp_path / "work"


def test_a_row_per_learning_with_its_first_feasible_iteration(tmp_path):
    out = tmp_path / "table.csv"
    run = subprocess.run([sys.executable, str(SCRIPT), str(store(tmp_path)), "--out", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    table = pd.read_csv(out).set_index("kind")
    assert list(table.index) == ["taskbased", "predefined"]  # by start: chained, then rest
    assert table.loc["predefined", ["key", "robot", "start", "seed", "iterations", "first_feasible"]].tolist() == \
        ["aaaa", "rand01", "rest", 2016, 2, 1]
    assert table.loc["predefined", "converged_at"] == 2  # three swarms at 2, one at 1: the median
    chained = table.loc["taskbased"]
    assert chained.converged_at == 2.5  # at 95 % of their last at iterations 3 and 2 (1.9: 95 % of 2.0; no progress: none)
    assert chained.first_feasible == 3 and chained.infeasible_first == 0.9 and chained.feasible == 1
    assert chained.iterations == 3 and chained.simulations == 1012 and pd.isna(chained.mean_cost)
    assert pd.isna(chained.seed)  # a file written before the seed was recorded


def test_an_empty_store_is_one_clear_error(tmp_path):
    run = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path), "--out", str(tmp_path / "t.csv")],
                         capture_output=True, text=True)
    assert run.returncode == 1 and "no primitives under" in run.stderr and not (tmp_path / "t.csv").exists()


def test_the_summary_gives_medians_per_start_kind_and_budget(tmp_path):
    out = tmp_path / "table.csv"
    subprocess.run([sys.executable, str(SCRIPT), str(store(tmp_path)), "--out", str(out)], check=True)
    table = pd.read_csv(out)
    full = table[table.kind == "taskbased"].assign(simulations=66020, iterations=100)  # chains_full's budget
    pd.concat([table, full]).to_csv(out, index=False)
    run = subprocess.run([sys.executable, str(SCRIPT), "--summary", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    rows = [[cell.strip() for cell in line.split("|")[1:6]] for line in run.stdout.splitlines()[2:]]
    assert rows == [["chained", "taskbased", "past the paper's", "1", "100"],
                    ["chained", "taskbased", "the paper's", "1", "3"],
                    ["rest", "predefined", "the paper's", "1", "2"]]  # 8,004 simulations: the paper's
    none = subprocess.run([sys.executable, str(SCRIPT), "--summary", str(out), "--seed", "1999"],
                          capture_output=True, text=True)
    assert none.returncode == 1 and "no rows" in none.stderr
    pd.concat([table, full.assign(failure="3-7")]).to_csv(out, index=False)  # a level-2 set
    healthy = subprocess.run([sys.executable, str(SCRIPT), "--summary", str(out), "--levels", "0", "1"],
                             capture_output=True, text=True)
    assert healthy.returncode == 0 and "past the paper's" not in healthy.stdout  # the level-2 set left out
