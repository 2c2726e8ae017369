import copy
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from modexp.config import ConfigError, check, load, robot_path

from conftest import ROOT, SCHEMA, load_config


def test_paper_config_has_the_papers_numbers(paper_config):
    c = paper_config
    assert c["robots"] == ["lizard", "quadropod"]
    assert (c["pso"]["particles"], c["pso"]["iterations"]) == (20, 100)
    assert c["primitives"]["predefined"] == ["left", "forward", "right", "back"]
    assert c["primitives"]["taskbased"] == 4
    assert c["failures"] == {"levels": [0, 1, 2, 3], "sample": None}
    assert (c["rrt"]["k_max"], c["rrt"]["runs"], c["rrt"]["d_goal"]) == (150, 20, 1.0)
    check(c)


@pytest.mark.parametrize("edit,key", [
    (lambda c: c["pso"].update(particles=-3), "particles"),
    (lambda c: c["pso"].update(particles="many"), "particles"),
    (lambda c: c["rrt"].update(k_max=0), "k_max"),
    (lambda c: c["cpg"].update(tempo=1), "tempo"),
    (lambda c: c.update(colour="red"), "colour"),
    (lambda c: c["figures"].update(fig11={"Dog": "1"}), "Dog"),
    (lambda c: c["physics"].update(cone="round"), "cone"),
    (lambda c: c.update(shard=0), "shard"),
])
def test_schema_refuses_bad_values_naming_the_key(paper_config, edit, key):
    config = copy.deepcopy(paper_config)
    edit(config)
    with pytest.raises(WorkflowError, match=key):
        validate(config, str(SCHEMA))


@pytest.mark.parametrize("edit,key", [
    (lambda c: c["cpg"].update(amplitude=[1.0, 0.5]), "cpg.amplitude"),
    (lambda c: c.update(robots=["octopus"]), "octopus"),
    (lambda c: c["failures"].update(levels=[0, 10]), "failures.levels"),
    (lambda c: c["rrt"].update(examples={"quadropod": ["9-2"]}), "rrt.examples.quadropod"),
    (lambda c: c["failures"].update(levels=[0, 9]), "at most 8"),
])
def test_semantic_checks_name_the_key(paper_config, edit, key):
    config = copy.deepcopy(paper_config)
    edit(config)
    with pytest.raises(ConfigError, match=key):
        check(config)


def test_examples_and_rows_of_robots_outside_the_study_are_skipped(paper_config):
    config = copy.deepcopy(paper_config)
    config.update(robots=["lizard"])  # the README's one-robot run: the Quadropod's example and row stay out
    config["rrt"]["examples"]["dog"] = ["99-98"]  # not checked: the Dog is not studied
    check(config)


def test_one_robot_overlay_runs_from_the_command_line(tmp_path):
    run = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2", "--config", "robots=[lizard]",
                          "--snakefile", str(ROOT / "Snakefile"), "--directory", str(tmp_path)],
                         capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "/primitives/lizard/taskbased/none.json" in run.stdout  # a plan was made (in the store: results/store/{key}/...)
    assert "quadropod/" not in run.stdout.replace("models/quadropod", "")  # modelled for Fig. 7, never learned


def test_negative_particle_count_stops_snakemake_before_any_job(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"pso": {"particles": -5}}))
    run = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--configfile", str(bad), "--directory", str(tmp_path),
                          "--snakefile", str(ROOT / "Snakefile")], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode != 0
    out = run.stdout + run.stderr
    assert "particles" in out and "-5" in out
    assert not (tmp_path / "results").exists()


@pytest.mark.parametrize("text,message", [
    ("pso: {particles: 3\n  iterations: [\n", "line 2, column 13: not valid YAML"),
    (None, "No such file or directory"),
    ("- 1\n- 2\n", "a config file holds a mapping of sections"),
    ("psoo: {particles: 3}\n", "'psoo' was unexpected); expected one of: seed, robots"),
    ("pso: {particles: -5}\n", "pso.particles: -5 is less than the minimum of 1"),
])
def test_overlay_mistakes_are_one_line_naming_the_file(tmp_path, text, message):
    overlay = tmp_path / "overlay.yaml"
    if text is not None:
        overlay.write_text(text)
    run = subprocess.run([sys.executable, "-m", "modexp", "config", str(overlay)], capture_output=True, text=True,
                         cwd=ROOT)
    assert run.returncode == 2 and run.stdout == ""
    assert run.stderr.count("\n") == 1 and str(overlay) in run.stderr and message in run.stderr


def test_misspelled_key_stops_snakemake_in_a_few_lines(tmp_path):
    overlay = tmp_path / "typo.yaml"
    overlay.write_text("psoo: {particles: 3}\n")
    run = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--configfile", str(overlay), "--directory",
                          str(tmp_path), "--snakefile", str(ROOT / "Snakefile")], capture_output=True, text=True,
                         cwd=ROOT)
    out = run.stdout + run.stderr
    assert run.returncode != 0 and "'psoo' was unexpected); expected one of" in out
    assert len(out.splitlines()) < 15


@pytest.mark.parametrize("script", ["taskbased_variants.py"])
def test_scripts_take_configfile_paths_as_snakemake_does(script):
    """Relative to the working directory: `--configfile config/quick.yaml`, and a wrong path is named as tried."""
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / script), "quadropod", "--configfile",
                          "config/nonesuch.yaml"], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 1 and f"{ROOT / 'config/nonesuch.yaml'}: No such file or directory" in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1


def test_taskbased_variants_reads_an_overlay_beside_the_working_directory(tmp_path):
    (tmp_path / "mine.yaml").write_text((ROOT / "config/smoke.yaml").read_text())
    run = subprocess.run([sys.executable, str(ROOT / "scripts/taskbased_variants.py"), "quadropod", "--configfile",
                          "mine.yaml", "--threads", "1"], capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "variant {}: hull" in run.stdout and "simulations" in run.stdout


SNAKE6 = """name: Snake6
description: six modules in a line, pitch and yaw alternating (a user's robot, outside config/robots)
modules:
  - {index: 0, hinge: pitch}
""" + "".join(f"  - {{index: {i}, parent: {i - 1}, face: front, hinge: {('yaw', 'pitch')[i % 2]}}}\n" for i in range(1, 6))


def own_robots(tmp_path, **files) -> Path:
    folder = tmp_path / "myrobots"
    folder.mkdir()
    for name, text in files.items():
        (folder / f"{name}.yaml").write_text(text)
    return folder


def test_own_robots_add_to_the_built_in_ones_and_the_gallery_follows(tmp_path):
    """An overlay with only robot_dir and robots: `modexp config` and a dry run pass, the
    built-in robots (reality.robot's Quadropod) are still found, and only the snake is drawn."""
    own_robots(tmp_path, snake6=SNAKE6)
    overlay = tmp_path / "mine.yaml"
    overlay.write_text("robot_dir: myrobots\nrobots: [snake6]\n")  # relative to the working directory
    check = subprocess.run([sys.executable, "-m", "modexp", "config", str(overlay)], capture_output=True, text=True,
                           cwd=ROOT)
    assert check.returncode == 2 and "myrobots: no such folder" in check.stderr  # ROOT has no myrobots
    overlay.write_text(f"robot_dir: {tmp_path / 'myrobots'}\nrobots: [snake6]\n")
    check = subprocess.run([sys.executable, "-m", "modexp", "config", str(overlay)], capture_output=True, text=True,
                           cwd=ROOT)
    assert check.returncode == 0, check.stderr
    overlay.write_text("robot_dir: myrobots\nrobots: [snake6]\n")
    run = subprocess.run([sys.executable, "-m", "snakemake", "-n", "-p", "--cores", "2", "--configfile", str(overlay),
                          "--snakefile", str(ROOT / "Snakefile"), "--directory", str(tmp_path)],
                         capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "/primitives/snake6/taskbased/0-2-4.json" in run.stdout
    assert "/models/snake6.png" in run.stdout and "/models/lizard.png" not in run.stdout
    assert str(ROOT / "config/robots/quadropod.yaml") in run.stdout  # Fig. 12's robot, built in


def test_a_users_robot_file_wins_over_the_built_in_one(tmp_path):
    folder = own_robots(tmp_path, dog=SNAKE6)
    config = load(ROOT, {"robot_dir": str(folder)})
    assert robot_path(config, "dog") == folder / "dog.yaml"
    assert robot_path(config, "quadropod") == ROOT / "config/robots/quadropod.yaml"
    assert check(config)["dog"].m == 6
    assert config["gallery"] == ["lizard", "quadropod", "dog", "sbot"]  # no robots set: the paper's gallery


def test_a_robot_in_no_folder_is_named_with_the_folders_tried(tmp_path):
    folder = own_robots(tmp_path, snake6=SNAKE6)
    with pytest.raises(ConfigError, match=f"robot 'eel': no robot file eel.yaml in {folder} or {ROOT / 'config/robots'}"):
        load(ROOT, {"robot_dir": str(folder), "robots": ["eel"]})


def test_a_sample_list_needs_one_entry_per_level():
    from modexp.config import ConfigError

    with pytest.raises(ConfigError, match="failures.sample: 2 entries for 4 levels"):
        load_config({"failures": {"sample": [None, 8]}})
    assert load_config("evidence.yaml")["failures"]["sample"] == [None, None, 8, 8]
