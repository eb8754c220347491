"""Studies on a Dask cluster: `python3 -m cagecheck.dask batch|crosscheck|region ...` (docs/cluster.md).

The scenes go to the cluster's workers one task each; the lines come back as the CLI writes them
(`cagecheck batch`, `cagecheck crosscheck --json`) and are appended to one JSON-lines file in the
run's order, resumable with --resume, whatever the number of workers or which of them dies: the
scheduler gives a killed worker's scene to another, and each scene's line is written once. With no
--scheduler it starts a local cluster of single-threaded worker processes on this machine.
"""

import argparse
import hashlib
import json
import os
import sys

from . import _core
from ._dask_client import SchedulerUnreachable, close_client, open_client
from . import verify_options as _verify_options


# What a worker runs: one scene's line (the library releases the GIL; the worker's own lock keeps
# calls one at a time even where a worker has several threads).
def _batch_task(index, path, family, seed, options):
    return _core.batch_line(index, path, family, seed, _verify_options(**options))


def _run_options_json(kind, options):
    # What the run's lines record as "options" (and a resumed run compares).
    if kind == "batch":
        return _core.batch_options_json(_verify_options(**options))
    return _core.crosscheck_options_json(options["variant"], options["dtheta"],
                                         options["time_limit"], options["max_arcs"])


def _crosscheck_task(index, path, family, seed, options):
    return _core.crosscheck_line(index, path, family, seed, options["variant"], options["dtheta"],
                                 options["time_limit"], options["max_arcs"])


def scene_origins(files=(), list_file=None, generate=None, seed=1, count=100, first=0):
    """The run's scenes as (index, path, family, seed): `cagecheck batch`'s numbering."""
    if list_file is not None:
        files = _core.read_scene_list(list_file)
    if generate is None:
        return [(i, str(p), "", 0) for i, p in enumerate(files)]
    families = _core.generator_families()
    out = []
    for k in range(count):
        i = first + k
        family = families[i % len(families)] if generate == "all" else generate
        out.append((i, "", family, seed))
    return out


class ResumeError(ValueError):
    """A --resume file that is not of this run (other scenes or options), or cannot be read."""


class _OrderedFile:
    """Appends lines in the run's order: position p is written once 0 .. p-1 are."""

    def __init__(self, path, keep):
        self._file = open(path, "a" if keep else "w")
        self._next = 0
        self._waiting = {}

    def put(self, position, line):
        self._waiting[position] = line
        while self._next in self._waiting:
            self._file.write(self._waiting.pop(self._next) + "\n")
            self._file.flush()
            self._next += 1

    @property
    def written(self):
        return self._next

    def close(self):
        self._file.close()


def _progress(done, total):
    if sys.stderr.isatty():
        sys.stderr.write(f"\r{done}/{total} scenes")
        if done == total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def run(kind, origins, output, options, client, resume=None, shard=None):
    """Sends the scenes of `origins` not yet in `resume` (and in the shard (I, N), if given) to
    `client`'s cluster and writes their lines to `output` in order. A `resume` file must be of
    this run (the same scenes and options), or ResumeError names its first line that is not.
    Returns (new lines written, new scenes asked for, the verdicts or crosscheck answers of every
    line the output file holds, kept and new, counted)."""
    from distributed import as_completed

    finished = set()
    keep = False
    shard_origins = [o for k, o in enumerate(origins) if shard is None or k % shard[1] == shard[0]]
    if resume is not None:
        # `cagecheck batch --resume`'s reading: whole lines only, a line cut off dropped, and every
        # line of this run (its scenes, its options), or nothing is kept.
        try:
            finished = _core.resumable_scene_numbers(resume, shard_origins,
                                                     _run_options_json(kind, options))
        except RuntimeError as e:  # another run's file, or one that cannot be read or cut
            raise ResumeError(str(e)) from None
        if not (os.path.exists(output) and os.path.samefile(resume, output)):
            text = _core.whole_lines(resume) if os.path.exists(resume) else ""
            with open(output, "w") as dst:
                dst.write(text)
        keep = True
    todo = [o for o in shard_origins if o[0] not in finished]
    task = _batch_task if kind == "batch" else _crosscheck_task
    out = _OrderedFile(output, keep)
    try:
        # A task's key names its scene and its options: the cluster may still hold the result of
        # an earlier run's task, which is reused only when it is the same computation.
        tag = hashlib.sha1(json.dumps([kind, options], sort_keys=True).encode()).hexdigest()[:12]
        futures = [client.submit(task, *o, options, key=f"cagecheck-{kind}-{tag}-{o[0]}-{o[1]}{o[2]}{o[3]}",
                                 pure=False, retries=1)
                   for o in todo]
        position = {f.key: p for p, f in enumerate(futures)}
        done = 0
        for future in as_completed(futures):
            out.put(position[future.key], future.result())
            done += 1
            _progress(done, len(todo))
    finally:
        out.close()
    return out.written, len(todo), file_counts(output)


def file_counts(path):
    """The verdicts (crosscheck: the exact answers) of the whole lines of a run's file, counted:
    what the file holds, not what one run added."""
    counts = {}
    if not os.path.exists(path):
        return counts
    for line in _core.whole_lines(path).splitlines():
        doc = json.loads(line)
        word = doc.get("verdict", doc.get("exact", "errors" if "error" in doc else "?"))
        counts[word] = counts.get(word, 0) + 1
    return counts


def _parser():
    p = argparse.ArgumentParser(
        prog="python3 -m cagecheck.dask",
        description="cagecheck batch or crosscheck on a Dask cluster (docs/cluster.md)")
    p.add_argument("kind", choices=["batch", "crosscheck"])
    p.add_argument("scenes", nargs="*", help="scene files")
    p.add_argument("--list", dest="list_file", help="a file naming the scene files, one per line")
    p.add_argument("--generate", help="generate scenes of this family instead (or all)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--count", type=int, default=100)
    p.add_argument("--first", type=int, default=0)
    p.add_argument("--shard", help="I/N: only every N-th scene from the I-th")
    p.add_argument("--resume", help="keep this file's lines and run only the scenes it lacks")
    p.add_argument("-o", "--output", required=True, help="the JSON-lines file to write")
    p.add_argument("--scheduler", help="tcp://HOST:8786 (default: a local cluster on this machine)")
    p.add_argument("--workers", type=int, default=os.cpu_count(),
                   help="worker processes of the local cluster (default: all cores)")
    p.add_argument("--connect-timeout", type=float, default=10.0,
                   help="seconds to reach --scheduler before giving up (exit 2)")
    p.add_argument("--threshold")
    p.add_argument("--mode", default="certified", choices=["certified", "sampled"])
    p.add_argument("--slices", type=int, default=360)
    p.add_argument("--initial-arcs", type=int, default=16)
    p.add_argument("--max-arcs", type=int, default=None,
                   help="arcs per scene (batch: 16384, crosscheck: 4096, as the CLI)")
    p.add_argument("--time-limit", type=float, default=None,
                   help="seconds per scene (batch: 60, crosscheck: 20, as the CLI)")
    p.add_argument("--disc-vertices", type=int, default=32)
    p.add_argument("--max-disc-vertices", type=int, default=256)
    p.add_argument("--bounds-tolerance", type=float, default=0.05)
    p.add_argument("--variant", default="sampled", choices=["sampled", "min-width"])
    p.add_argument("--dtheta", type=float, default=1.0)
    return p


def _options(a):
    if a.kind == "crosscheck":
        return {"variant": a.variant, "dtheta": a.dtheta,
                "time_limit": 20.0 if a.time_limit is None else a.time_limit,
                "max_arcs": 4096 if a.max_arcs is None else a.max_arcs}
    options = {"mode": a.mode, "threshold": a.threshold, "slices": a.slices,
               "initial_arcs": a.initial_arcs,
               "max_arcs": 16384 if a.max_arcs is None else a.max_arcs,
               "time_limit": 60.0 if a.time_limit is None else a.time_limit,
               "disc_vertices": a.disc_vertices, "max_disc_vertices": a.max_disc_vertices,
               "bounds_tolerance": a.bounds_tolerance}
    _verify_options(**options)  # a value out of range fails here, before any cluster starts
    return options


def _shard(text):
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise ValueError(f"--shard {text}: expected I/N, two whole numbers with 0 <= I < N")
    if not 0 <= i < n:
        raise ValueError(f"--shard {text}: I must be below N (I from 0 to N - 1)")
    return i, n


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["region"]:
        from . import _dask_region
        return _dask_region.main(argv[1:])
    a = _parser().parse_args(argv)
    try:
        if (len(a.scenes) > 0) + (a.list_file is not None) + (a.generate is not None) != 1:
            raise ValueError("give scene files, --list FILE or --generate FAMILY (one of them)")
        if a.generate is not None and a.generate != "all" and a.generate not in _core.generator_families():
            raise ValueError(f"--generate {a.generate}: not a family ({', '.join(_core.generator_families())}, all)")
        if a.workers is not None and a.workers < 1:
            raise ValueError(f"--workers: must be at least 1, found {a.workers}")
        options = _options(a)
        shard = _shard(a.shard) if a.shard else None
    except ValueError as e:
        print(f"cagecheck.dask: {e}", file=sys.stderr)
        return 64
    try:
        origins = scene_origins(a.scenes, a.list_file, a.generate, a.seed, a.count, a.first)
    except RuntimeError as e:
        print(f"cagecheck.dask: {e}", file=sys.stderr)
        return 2
    try:
        client, cluster = open_client(a.scheduler, a.connect_timeout, a.workers)
    except SchedulerUnreachable as e:
        print(f"cagecheck.dask: {e}", file=sys.stderr)
        return 2
    try:
        written, asked, counts = run(a.kind, origins, a.output, options, client, a.resume, shard)
    except ResumeError as e:  # a --resume file of another run: nothing was written
        print(f"cagecheck.dask: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"interrupted; --resume {a.output} goes on from there", file=sys.stderr)
        return 130
    finally:
        close_client(client, cluster)
    words = ", ".join(f"{n} {w}" for w, n in sorted(counts.items()))
    held = sum(counts.values())
    print(f"cagecheck.dask {a.kind}: {held} scene{'' if held == 1 else 's'} in {a.output} "
          f"({held - written} kept, {written} new){': ' + words if words else ''}")
    if a.kind == "crosscheck":
        # The matrices of the whole file, as `cagecheck crosscheck` prints them.
        with open(a.output) as f:
            print(_core.crosscheck_text(f.read().splitlines()), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
