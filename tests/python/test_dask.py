"""`python3 -m cagecheck.dask` against `cagecheck batch --jobs 1` and `crosscheck --json`, on a
LocalCluster of two single-threaded worker processes, also when a worker is killed mid-run
(docs/cluster.md)."""

import json
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest

distributed = pytest.importorskip("distributed")
# Debian 12's tornado and distributed: a deprecation inside tornado, not ours.
pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")

import cagecheck.dask as cd  # noqa: E402

DATA = Path(__file__).resolve().parents[2] / "data"
CLI = os.environ.get("CAGECHECK_CLI", "cagecheck")
OPTIONS = {"mode": "certified", "threshold": None, "slices": 360, "initial_arcs": 16,
           "max_arcs": 512, "time_limit": 60.0, "disc_vertices": 32, "max_disc_vertices": 256,
           "bounds_tolerance": 1.0}


def untimed(path):
    lines = []
    for line in Path(path).read_text().splitlines():
        doc = json.loads(line)
        doc.pop("seconds", None)
        doc.pop("decentral_seconds", None)
        lines.append(json.dumps(doc, sort_keys=True))
    return lines


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def local_batch(tmp_path, *args):
    out = tmp_path / "local.jsonl"
    subprocess.run([CLI, "batch", *args, "--jobs", "1", "--bounds-tolerance", "1",
                    "--max-arcs", "512", "-o", str(out)], check=True, capture_output=True)
    return untimed(out)


def test_batch_lines_equal_the_cli(tmp_path, client):
    files = sorted(str(p) for p in (DATA / "examples").glob("*.yaml"))
    out = tmp_path / "dask.jsonl"
    written, asked, counts = cd.run("batch", cd.scene_origins(files), str(out), OPTIONS, client)
    assert written == asked == len(files)
    assert untimed(out) == local_batch(tmp_path, *files)
    assert sum(counts.values()) == len(files)


def test_generated_batch_survives_a_killed_worker(tmp_path, client):
    origins = cd.scene_origins(generate="holed", seed=3, count=12)
    out = tmp_path / "dask.jsonl"
    pids = list(client.run(os.getpid).values())
    killed = threading.Event()

    def kill_one():
        # Once the run is under way, one worker dies mid-task: its scene goes to another.
        time.sleep(0.6)
        os.kill(pids[0], signal.SIGKILL)
        killed.set()

    threading.Thread(target=kill_one).start()
    written, asked, _ = cd.run("batch", origins, str(out), OPTIONS, client)
    assert killed.is_set()
    assert written == asked == 12
    lines = untimed(out)
    assert [json.loads(l)["index"] for l in lines] == list(range(12))  # each once, in order
    assert lines == local_batch(tmp_path, "--generate", "holed", "--seed", "3", "--count", "12")


def test_resume_keeps_lines_and_runs_the_rest(tmp_path, client):
    origins = cd.scene_origins(generate="all", seed=5, count=8)
    full = tmp_path / "full.jsonl"
    cd.run("batch", origins, str(full), OPTIONS, client)
    part = tmp_path / "part.jsonl"
    text = full.read_text().splitlines(keepends=True)
    part.write_text("".join(text[:3]) + text[3][:25])  # three lines, then one cut off
    written, asked, _ = cd.run("batch", origins, str(part), OPTIONS, client, resume=str(part))
    assert asked == 5 and written == 5
    assert untimed(part) == untimed(full)


def test_resume_refuses_another_runs_file(tmp_path, client):
    # Issue 36, item 1: lines matched by index alone kept another run's results.
    generated = tmp_path / "gen.jsonl"
    cd.run("batch", cd.scene_origins(generate="all", seed=5, count=4), str(generated), OPTIONS,
           client)
    files = sorted(str(p) for p in (DATA / "examples").glob("*.yaml"))[:4]
    out = tmp_path / "out.jsonl"
    with pytest.raises(cd.ResumeError, match=r"gen.jsonl:1: cannot resume from this file: scene 0 "
                                             r"is the generator .* in this run the file"):
        cd.run("batch", cd.scene_origins(files), str(out), OPTIONS, client, resume=str(generated))
    assert not out.exists()
    with pytest.raises(cd.ResumeError, match="verified with max_arcs 512, this run uses 256"):
        cd.run("batch", cd.scene_origins(generate="all", seed=5, count=4), str(out),
               dict(OPTIONS, max_arcs=256), client, resume=str(generated))
    assert not out.exists()


def test_the_command_line_refuses_no_workers_and_an_unreachable_scheduler(tmp_path):
    scene = str(DATA / "examples" / "square-two-robots.yaml")
    out = tmp_path / "none.jsonl"
    for workers in ("0", "-1"):
        r = subprocess.run(["/usr/bin/python3", "-m", "cagecheck.dask", "batch", scene, "-o",
                            str(out), "--workers", workers], capture_output=True, text=True,
                           env=dict(os.environ), timeout=60)
        assert r.returncode == 64 and "--workers: must be at least 1" in r.stderr
        assert not out.exists()
    start = time.monotonic()
    r = subprocess.run(["/usr/bin/python3", "-m", "cagecheck.dask", "batch", scene, "-o", str(out),
                        "--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "2"],
                       capture_output=True, text=True, env=dict(os.environ), timeout=120)
    assert r.returncode == 2, r.stderr
    assert "cannot reach the scheduler at tcp://127.0.0.1:9" in r.stderr
    assert "Traceback" not in r.stderr
    assert time.monotonic() - start < 60
    assert not out.exists()


def test_a_region_on_the_cluster_is_the_clis(tmp_path, client):
    # Issue 37: the quadtree a level at a time, its cells on the workers, recorded in order.
    from cagecheck import _dask_region, Scene
    ring = DATA / "examples" / "square-ring-of-four.yaml"
    options = dict(robot=0, box=("3/2", -1, "7/2", 1), resolution="1/8", max_arcs=512,
                   time_limit=600.0)
    text, svg = _dask_region.run(Scene.from_file(ring), options, client)
    ours = json.loads(text)["region"]
    cli = json.loads(subprocess.run(
        [CLI, "region", str(ring), "--robot", "0", "--box", "3/2,-1,7/2,1", "--resolution", "1/8",
         "--max-arcs", "512", "--time-limit", "600", "--json", "--jobs", "1"],
        check=True, capture_output=True, text=True).stdout)["region"]
    ours.pop("seconds"), cli.pop("seconds")
    assert ours == cli
    assert "region-caged" in svg


def test_a_region_whose_budget_is_spent_is_the_clis(client):
    # The budget spent before any cell: every cell the time budget's, the CLI's note, on both.
    from cagecheck import _dask_region, Scene
    ring = DATA / "examples" / "square-ring-of-four.yaml"
    options = dict(robot=0, box=("3/2", -1, "7/2", 1), resolution="1/8", budget=1e-6)
    text, _ = _dask_region.run(Scene.from_file(ring), options, client)
    ours = json.loads(text)["region"]
    cli = json.loads(subprocess.run(
        [CLI, "region", str(ring), "--robot", "0", "--box", "3/2,-1,7/2,1", "--resolution", "1/8",
         "--budget", "1e-6", "--json", "--jobs", "1"],
        capture_output=True, text=True).stdout)["region"]
    ours.pop("seconds"), cli.pop("seconds")
    assert ours == cli
    assert ours["area"]["undecided"] > 0 and ours["area"]["caged"] == 0
    assert "the time budget ended the search" in ours["note"]


def test_other_options_are_another_computation(tmp_path, client):
    # The same scene twice on one cluster: with other options it is computed again, not reused.
    origins = cd.scene_origins([str(DATA / "examples" / "annulus-robot-in-hole.yaml")])
    loose, tight = tmp_path / "loose.jsonl", tmp_path / "tight.jsonl"
    cd.run("batch", origins, str(loose), OPTIONS, client)
    # (The proof leaves the annulus's bounds 2% apart: a tolerance of 1% tightens them.)
    cd.run("batch", origins, str(tight), dict(OPTIONS, bounds_tolerance=0.01), client)
    upper = [json.loads(p.read_text())["max_displacement"]["upper"] for p in (loose, tight)]
    assert upper[1] < upper[0]
    assert "bounds_gap" in json.loads(tight.read_text())


def test_crosscheck_lines_equal_the_cli(tmp_path, client):
    out = tmp_path / "cross.jsonl"
    options = {"variant": "sampled", "dtheta": 1.0, "time_limit": 20.0, "max_arcs": 512}
    cd.run("crosscheck", cd.scene_origins(generate="all", seed=1, count=10), str(out), options,
           client)
    cli = subprocess.run([CLI, "crosscheck", "--generate", "all", "--seed", "1", "--count", "10",
                          "--jobs", "1", "--max-arcs", "512", "--json"],
                         check=True, capture_output=True, text=True).stdout.splitlines()
    theirs = []
    for line in cli:
        doc = json.loads(line)
        if "summary" in doc:
            continue
        doc.pop("seconds", None)
        doc.pop("decentral_seconds", None)
        theirs.append(json.dumps(doc, sort_keys=True))
    assert sorted(untimed(out)) == sorted(theirs)


def test_crosscheck_command_prints_the_matrices(tmp_path):
    out = tmp_path / "cmd.jsonl"
    r = subprocess.run(["/usr/bin/python3", "-m", "cagecheck.dask", "crosscheck", "--generate",
                        "ring", "--count", "4", "--max-arcs", "512", "--workers", "1", "-o",
                        str(out)], capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    assert "decentralized closed" in r.stdout and "false closures:" in r.stdout
    assert len(out.read_text().splitlines()) == 4


def test_the_command_line(tmp_path):
    out = tmp_path / "cmd.jsonl"
    scene = str(DATA / "examples" / "square-two-robots.yaml")
    r = subprocess.run(["/usr/bin/python3", "-m", "cagecheck.dask", "batch", scene, "-o", str(out),
                        "--workers", "1"], capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    assert f"1 scene in {out} (0 kept, 1 new): 1 escapes" in r.stdout
    assert json.loads(out.read_text())["verdict"] == "escapes"
    bad = subprocess.run(["/usr/bin/python3", "-m", "cagecheck.dask", "batch", scene, "-o",
                          str(tmp_path / "bad.jsonl"), "--bounds-tolerance", "2"],
                         capture_output=True, text=True, env=dict(os.environ))
    assert bad.returncode == 64 and "bounds_tolerance" in bad.stderr
    assert not (tmp_path / "bad.jsonl").exists()
