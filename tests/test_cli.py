"""Bad input on the command line: one clear error, a non-zero exit, no output written."""

import json
import subprocess
import sys

import pytest
import yaml

from conftest import ROOT


def modexp(*args):
    return subprocess.run([sys.executable, "-m", "modexp", *map(str, args)], capture_output=True, text=True, cwd=ROOT)


def test_malformed_robot_file_names_the_module_and_writes_nothing(tmp_path, smoke_config):
    data = yaml.safe_load((ROOT / "config/robots/quadropod.yaml").read_text())
    data["modules"][4]["parent"] = 77
    robot = tmp_path / "bad.yaml"
    robot.write_text(yaml.safe_dump(data))
    settings = json.dumps({k: smoke_config[k] for k in ("module", "servo", "physics", "scene")})
    run = modexp("model", "--robot", robot, "--settings", settings, "--xml", tmp_path / "m.xml",
                 "--schematic", tmp_path / "m.png")
    assert run.returncode == 2
    assert "module 4: unknown parent 77" in run.stderr and "Traceback" not in run.stderr
    assert not (tmp_path / "m.xml").exists() and not (tmp_path / "m.png").exists()


def test_missing_input_file_and_bad_settings_are_one_line_errors(tmp_path):
    run = modexp("evaluate", "--model", tmp_path / "none.xml", "--robot", "q", "--strategy", "r",
                 "--primitives", tmp_path / "p.json", "--settings", "{}", "--out", tmp_path / "t.csv",
                 "--details", tmp_path / "t.json")
    assert run.returncode == 2 and "Traceback" not in run.stderr and "none.xml" in run.stderr
    run = modexp("predefined", "--model", tmp_path / "m.xml", "--robot", "q", "--settings", "[1,", "--out", tmp_path / "o")
    assert run.returncode != 0 and "not valid JSON" in run.stderr
    run = modexp("evaluate", "--strategy", "x")
    assert run.returncode == 2 and "invalid choice" in run.stderr
    assert list(tmp_path.iterdir()) == []


def test_same_seed_same_results_at_one_and_two_threads(tmp_path, smoke_config):
    """Learning and evaluation jobs write byte-identical files whatever the thread count."""
    from modexp.model import model_xml
    from modexp.robot import load_robot

    model = tmp_path / "quadropod.xml"
    model.write_text(model_xml(load_robot(ROOT / "config/robots/quadropod.yaml"), smoke_config))
    settings = json.dumps({k: smoke_config[k] for k in ("seed", "module", "cpg", "pso", "primitives", "rrt", "scene")})
    outputs = {}
    for threads in (1, 2):
        learned = tmp_path / f"taskbased{threads}.json"
        run = modexp("taskbased", "--model", model, "--robot", "quadropod", "--broken", "2-6", "--settings", settings,
                     "--threads", threads, "--out", learned)
        assert run.returncode == 0, run.stderr
        trials = tmp_path / f"trials{threads}.csv"
        run = modexp("evaluate", "--model", model, "--robot", "quadropod", "--broken", "2-6", "--strategy", "m",
                     "--primitives", learned, "--settings", settings, "--threads", threads, "--out", trials,
                     "--details", tmp_path / f"details{threads}.json")
        assert run.returncode == 0, run.stderr
        outputs[threads] = [path.read_bytes() for path in (learned, trials, tmp_path / f"details{threads}.json")]
    assert outputs[1] == outputs[2]  # byte-identical: no timings in results
    shard = [tmp_path / f"shard{k}.json" for k in range(2)]
    run = modexp("evaluate", "--model", model, "--robot", "quadropod", "--broken", "2-6", "none", "--strategy", "m",
                 "--primitives", learned, learned, "--settings", settings, "--out", *shard, "--details", shard[0])
    assert run.returncode == 2 and "--details names 1 files for 2 failure sets" in run.stderr
    assert not any(path.exists() for path in shard)


@pytest.mark.parametrize("content,problem", [
    ("truncate", "not valid JSON"),
    ("{}", "not a primitives file ('kind' is a required property"),
    ("[1, 2]", "not a primitives file ([1, 2] is not of type 'object'"),
    ("wrong robot", "do not fit a robot of 9 modules"),
])
def test_corrupted_intermediate_file_is_named_with_the_way_out(tmp_path, smoke_config, content, problem):
    from modexp.model import model_xml
    from modexp.robot import load_robot

    model = tmp_path / "quadropod.xml"
    model.write_text(model_xml(load_robot(ROOT / "config/robots/quadropod.yaml"), smoke_config))
    good = {"kind": "predefined", "failure": "none", "robot": "quadropod", "history": [[1.0]], "simulations": 1,
            "primitives": [{"name": "left", "params": [[0.1, 0.0, 1.0, 0.0]] * 14, "cost": 1.0, "feasible": True,
                            "reason": "feasible", "end_pose": {"x": 0, "y": 0, "z": 0, "yaw": 0}, "displacement": 0,
                            "trajectory": [[0, 0]]}]}
    primitives = tmp_path / "predefined.json"
    text = {"truncate": json.dumps(good)[:300], "wrong robot": json.dumps(good)}.get(content, content)
    primitives.write_text(text)
    settings = json.dumps({k: smoke_config[k] for k in ("seed", "module", "cpg", "primitives", "rrt", "scene")})
    run = modexp("evaluate", "--model", model, "--robot", "quadropod", "--strategy", "r", "--primitives", primitives,
                 "--settings", settings, "--out", tmp_path / "t.csv", "--details", tmp_path / "t.json")
    assert run.returncode == 2 and "Traceback" not in run.stderr
    line, = run.stderr.strip().splitlines()[-1:]
    assert str(primitives) in line and problem in line and "remove it and rerun Snakemake" in line
    assert not (tmp_path / "t.csv").exists() and not (tmp_path / "t.json").exists()


def test_corrupted_model_file_is_named_with_the_way_out(tmp_path, smoke_config):
    from modexp.model import model_xml
    from modexp.robot import load_robot

    model = tmp_path / "quadropod.xml"
    model.write_text(model_xml(load_robot(ROOT / "config/robots/quadropod.yaml"), smoke_config)[:2000])
    settings = json.dumps({k: smoke_config[k] for k in ("seed", "module", "cpg", "pso", "primitives")})
    run = modexp("predefined", "--model", model, "--robot", "quadropod", "--settings", settings, "--out", tmp_path / "p.json")
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert f"{model}: not a MuJoCo model" in run.stderr and "remove it and rerun Snakemake" in run.stderr
    assert not (tmp_path / "p.json").exists()


def test_config_check_runs_in_a_work_directory_outside_the_checkout(tmp_path):
    """`modexp config` in a study's own folder (snakemake -d): the overlay and its robot folder
    there, the workflow's config/config.yaml from the checkout."""
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine/eel3.yaml").write_text(yaml.safe_dump({"name": "Eel3", "modules": [
        {"index": 0, "hinge": "pitch"}, {"index": 1, "parent": 0, "face": "front", "hinge": "yaw"},
        {"index": 2, "parent": 1, "face": "front", "hinge": "pitch"}]}))
    (tmp_path / "over.yaml").write_text("robot_dir: mine\nrobots: [eel3]\nfailures: {levels: [0, 1]}\n")
    run = subprocess.run([sys.executable, "-m", "modexp", "config", "over.yaml"], capture_output=True, text=True,
                         cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert "robots ['eel3']" in run.stdout
