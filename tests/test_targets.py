"""Every file a study shows is a target and is never stale: each path of docs/outputs.md can be
named on the command line in a fresh folder; a deleted trials file or model is rebuilt with the
same bytes; the study folder shows what its config computes with or without Snakemake's records
(a copy without .snakemake, an edited file, deleted links, a deleted key folder)."""

import re
import shutil

import pytest

from conftest import ROOT, snakemake  # and the smoke_study fixture
from test_store import COMPUTED
from test_workflow import planned

# Values for the table's wildcards on the smoke study, and the overlays some rows need.
WILDCARDS = {"robot": "quadropod", "broken": "2-6", "strategy": "r", "comparison": "pair", "name": "narrow"}
NEEDS = {"results/comparisons/": "scenarios: {narrow: {}}\ncomparison: pair\n",
         "results/morphology/": "morphology: {count: 1}\n",
         "results/tables/fig12_supplement": "reality: {supplement: 4}\n",
         "results/figures/fig12_supplement": "reality: {supplement: 4}\n"}
NOT_TARGETS = ("results/store/", "results/logs/", "results/benchmarks/", "results/morphology/robots/")


def documented_paths() -> list[str]:
    """The paths of docs/outputs.md's table: each backquoted path, `.ext` after one its sibling,
    {a,b} and fig07..fig11 expanded, the wildcards filled in."""
    paths = []
    for row in (ROOT / "docs/outputs.md").read_text().splitlines():
        if not row.startswith("| `"):
            continue
        last = None
        for item in re.findall(r"`([^`]+)`", row.split(" | ")[0]):
            if item.startswith("."):
                item = re.sub(r"\.[a-z0-9]+$", item, last)
            elif not item.startswith("results/"):
                item = f"{last.rsplit('/', 1)[0]}/{item}"
            last = item
            if item.startswith(NOT_TARGETS):
                continue
            for path in expand(item):
                paths.append(path.format(**WILDCARDS))
    return [p for p in dict.fromkeys(paths) if not p.startswith(NOT_TARGETS) and not p.endswith("/")]


def expand(item: str) -> list[str]:
    if match := re.search(r"\{([a-z0-9]+(?:,[a-z0-9]+)+)\}", item):
        return [p for choice in match[1].split(",") for p in expand(item.replace(match[0], choice, 1))]
    if match := re.search(r"fig07\.\.fig11", item):
        return [p for n in ("07", "08", "09", "10", "11") for p in expand(item.replace(match[0], f"fig{n}"))]
    if item.endswith("/..."):  # a study's folder in the same layout: a table and a trials file of it
        return [item.replace("...", "tables/sratio.csv"), item.replace("...", "trials/{robot}/{strategy}/{broken}.csv")]
    return [item.replace("fig08.", "fig08_quadropod_2-6.").replace("published/{name}", "published/full")]


def test_the_table_lists_the_study_s_files():
    paths = documented_paths()
    assert {"results/trials/quadropod/r/2-6.csv", "results/models/quadropod.png", "results/figures/fig09.pdf",
            "results/videos/fig11/quadropod/2-6.gif", "results/comparisons/pair/narrow/tables/sratio.csv",
            "results/figures/fig08_quadropod_2-6.pdf", "results/published/full.json"} <= set(paths)


def test_every_documented_path_is_a_target_in_a_fresh_folder(tmp_path):
    paths = documented_paths()
    groups = {}
    for path in paths:
        need = next((overlay for prefix, overlay in NEEDS.items() if path.startswith(prefix)), "")
        groups.setdefault(need, []).append(path)
    for n, (overlay, targets) in enumerate(groups.items()):
        (tmp_path / f"o{n}.yaml").write_text(overlay or "{}\n")
        run = snakemake(tmp_path, "-n", *targets, overlays=[tmp_path / f"o{n}.yaml"])
        assert run.returncode == 0, (targets, run.stderr[-3000:])


@pytest.mark.parametrize("target", ["videos", "all videos"])
def test_the_videos_plan_in_a_fresh_folder(tmp_path, target):
    run = snakemake(tmp_path, "-n", *target.split())
    assert run.returncode == 0 and planned(run).get("render_plan"), run.stderr[-3000:]


def copy_of(smoke_study, tmp_path, records=True):
    workdir = tmp_path / "study"
    shutil.copytree(smoke_study, workdir, symlinks=True)  # modification times kept, as a tarball keeps them
    if not records:
        shutil.rmtree(workdir / ".snakemake")
    return workdir


def test_a_deleted_trials_file_and_model_are_rebuilt_with_the_same_bytes(smoke_study, tmp_path):
    workdir = copy_of(smoke_study, tmp_path)
    shown = [workdir / "results/trials/quadropod/r/none.csv", workdir / "results/models/lizard.xml"]
    before = [path.read_bytes() for path in shown]
    for path in shown:
        path.resolve().unlink()
        path.unlink()
    targets = [str(p.relative_to(workdir)) for p in shown]
    jobs = planned(snakemake(workdir, "-n", *targets))
    assert jobs == {"evaluate": 1, "view_evaluate": 1, "model": 1, "view_model": 1}, jobs
    run = snakemake(workdir, *targets)
    assert run.returncode == 0, run.stderr[-3000:]
    assert [path.read_bytes() for path in shown] == before


def test_a_planner_overlay_plans_the_evaluation_without_snakemake_s_records(smoke_study, tmp_path):
    """With the records, test_workflow.py's planner tests; without, only the links can tell."""
    workdir = copy_of(smoke_study, tmp_path, records=False)
    (tmp_path / "k9.yaml").write_text("rrt: {k_max: 9}\n")
    run = snakemake(workdir, "-n", overlays=[tmp_path / "k9.yaml"])
    jobs = planned(run)
    evaluated = len(list((smoke_study / "results/trials").rglob("*.csv")))
    assert jobs.get("evaluate") == evaluated and not {"model", "predefined", "adapted", "taskbased"} & set(jobs), jobs
    out = run.stdout + run.stderr
    assert "evaluate in results/trials/lizard/r/: key" in out and "rrt.k_max: 8 -> 9" in out


def test_an_edited_file_is_shown_again_as_computed(smoke_study, tmp_path):
    workdir = copy_of(smoke_study, tmp_path, records=False)
    shown = workdir / "results/trials/lizard/r/none.csv"
    before = shown.read_bytes()
    shown.unlink()
    shown.write_bytes(before.replace(b"True", b"False"))
    jobs = planned(snakemake(workdir, "-n"))
    assert jobs.get("view_evaluate") == 1 and not COMPUTED & set(jobs), jobs
    run = snakemake(workdir, str(shown.relative_to(workdir)))
    assert run.returncode == 0, run.stderr[-3000:]
    assert shown.is_symlink() and shown.read_bytes() == before
    assert "an edited file" in run.stdout + run.stderr


def test_deleted_links_come_back_and_a_deleted_key_folder_reruns_its_stage_and_what_follows(smoke_study, tmp_path):
    workdir = copy_of(smoke_study, tmp_path)
    links = [p for p in (workdir / "results").rglob("*") if p.is_symlink()]
    for link in links:
        link.unlink()
    jobs = planned(snakemake(workdir, "-n"))
    assert not COMPUTED & set(jobs), jobs
    run = snakemake(workdir)
    assert run.returncode == 0, run.stderr[-3000:]
    assert [link for link in links if not (link.is_symlink() and link.exists())] == []
    taskbased = (workdir / "results/primitives/lizard/taskbased/none.json").resolve().parents[3]
    shutil.rmtree(taskbased)
    jobs = planned(snakemake(workdir, "-n"))
    assert jobs.get("taskbased") == 3 and jobs.get("evaluate") == 2, jobs  # the Lizard's m: 2 sets, and Fig. 11's row
    assert not {"model", "scene", "predefined", "adapted", "execute"} & set(jobs), jobs


def test_touch_after_a_config_change_leaves_no_view_on_the_old_key(smoke_study, tmp_path):
    """--touch marks the jobs done without running them: the views still link to the old key,
    and the next run makes them (and what they need) as the config says."""
    workdir = copy_of(smoke_study, tmp_path)
    (tmp_path / "k9.yaml").write_text("rrt: {k_max: 9}\n")
    touched = snakemake(workdir, "--touch", overlays=[tmp_path / "k9.yaml"])
    assert touched.returncode == 0, touched.stderr[-3000:]
    jobs = planned(snakemake(workdir, "-n", overlays=[tmp_path / "k9.yaml"]))
    assert jobs.get("evaluate") == len(list((smoke_study / "results/trials").rglob("*.csv"))), jobs
