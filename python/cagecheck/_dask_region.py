"""`python3 -m cagecheck.dask region SCENE --robot K ...`: a caging region on a Dask cluster
(docs/cluster.md). The quadtree is computed a level at a time: the level's cells go to the
cluster's workers one task each, and their outcomes are recorded in the cells' order, so the
report is the one `cagecheck region --json` writes, whatever the workers (but for `seconds`)."""

import argparse
import os
import sys
import time

from . import _core, region_args
from ._dask_client import SchedulerUnreachable, close_client, open_client
from ._scene import Scene


# A cell not classified because the region's time budget was spent (RegionRun::classify's).
_BUDGET_OUTCOME = _core.region_budget_outcome()


def _classify(scene_yaml, options, resolution, without, task, deadline):
    # What a worker runs: one cell (the library releases the GIL; one call at a time), unless
    # the budget is spent (`deadline`, the client's clock: a limit, never a verdict).
    if time.time() > deadline:
        return _BUDGET_OUTCOME
    scene = _core.parse_scene(scene_yaml, "<region scene>")
    return _core.region_classify(scene, region_args(**options), resolution, without, task)


def run(scene, options, client):
    """The region of `scene` (a Scene) with `options` (the keywords of cagecheck.region_args) on
    `client`'s cluster: (the report's JSON text, its SVG)."""
    from distributed import wait

    args = region_args(**options)
    runner = _core.RegionRunner(scene._scene, args)
    deadline = time.time() + args.budget
    text = scene.to_yaml()
    resolution, without = runner.resolution(), runner.without()
    scene_future = client.scatter(text, broadcast=True)
    level = runner.next_level()
    while level:
        # Once the budget is spent every worker answers at once (_classify), as RegionRun's
        # cells do in the CLI, and finish() gives up what is left.
        futures = [client.submit(_classify, scene_future, options, resolution, without, task,
                                 deadline, pure=False, retries=1) for task in level]
        wait(futures)
        for task, future in zip(level, futures):
            runner.record(task, future.result())
        level = runner.next_level()
    return runner.finish()


def _parser():
    p = argparse.ArgumentParser(prog="python3 -m cagecheck.dask region",
                                description="cagecheck region on a Dask cluster (docs/cluster.md)")
    p.add_argument("scene", help="scene file")
    p.add_argument("--robot", type=int, required=True)
    p.add_argument("--box", help="x0,y0,x1,y1 (exact numbers)")
    p.add_argument("--resolution")
    p.add_argument("--time-limit", type=float, default=20.0)
    p.add_argument("--max-arcs", type=int, default=4096)
    p.add_argument("--budget", type=float, default=600.0)
    p.add_argument("--decentral", action="store_true")
    p.add_argument("--variant", default="sampled", choices=["sampled", "min-width"])
    p.add_argument("--dtheta", type=float, default=1.0)
    p.add_argument("-o", "--output", required=True, help="the JSON report to write")
    p.add_argument("--svg", help="also draw the region")
    p.add_argument("--scheduler", help="tcp://HOST:8786 (default: a local cluster on this machine)")
    p.add_argument("--workers", type=int, default=os.cpu_count())
    p.add_argument("--connect-timeout", type=float, default=10.0)
    return p


def main(argv):
    a = _parser().parse_args(argv)
    try:
        if a.workers < 1:
            raise ValueError(f"--workers: must be at least 1, found {a.workers}")
        box = a.box.split(",") if a.box else None
        options = dict(robot=a.robot, box=box, resolution=a.resolution, time_limit=a.time_limit,
                       max_arcs=a.max_arcs, budget=a.budget, decentral=a.decentral,
                       variant=a.variant, dtheta=a.dtheta)
        region_args(**options)  # a value out of range fails here, before any cluster starts
    except (TypeError, ValueError) as e:
        print(f"cagecheck.dask region: {e}", file=sys.stderr)
        return 64
    try:
        scene = Scene.from_file(a.scene)
        if a.robot >= scene.robot_count:
            raise ValueError(f"--robot {a.robot}: the scene has {scene.robot_count} robots")
    except ValueError as e:
        print(f"cagecheck.dask region: {e}", file=sys.stderr)
        return 2 if isinstance(e, _core.SceneError) else 64
    try:
        client, cluster = open_client(a.scheduler, a.connect_timeout, a.workers)
    except SchedulerUnreachable as e:
        print(f"cagecheck.dask region: {e}", file=sys.stderr)
        return 2
    try:
        text, svg = run(scene, options, client)
    except KeyboardInterrupt:
        print("interrupted; nothing written", file=sys.stderr)
        return 130
    finally:
        close_client(client, cluster)
    with open(a.output, "w") as f:
        f.write(text)
    if a.svg:
        with open(a.svg, "w") as f:
            f.write(svg)
    print(f"cagecheck.dask region: robots[{a.robot}] -> {a.output}")
    return 0
