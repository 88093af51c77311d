"""Run LAMMPS decks with the DPD-ROT plugin (the readers of their output are in readers.py).

The build directory comes from $DPDROT_BUILD, else <repo>/build. Decks are run
through build/lmp (which sets the library path), optionally under mpirun.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


class LammpsError(RuntimeError):
    """A LAMMPS run that failed: carries the ERROR line and the full output."""

    def __init__(self, message: str, output: str, returncode: int):
        super().__init__(message)
        self.output = output
        self.returncode = returncode


@dataclass
class Build:
    path: Path

    @classmethod
    def find(cls) -> "Build":
        path = Path(os.environ.get("DPDROT_BUILD", REPO / "build")).resolve()
        if not (path / "dpdrotplugin.so").exists():
            raise FileNotFoundError(f"no dpdrotplugin.so in {path}: run scripts/setup.sh")
        return cls(path)

    @property
    def lmp(self) -> Path:
        return self.path / "lmp"

    @property
    def plugin(self) -> Path:
        return self.path / "dpdrotplugin.so"


def mpirun_prefix(nprocs: int) -> list[str]:
    if nprocs <= 1:
        return []
    return ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)]


def thread_count() -> int:
    """The OpenMP threads of a run: $DPDROT_THREADS, 1 by default."""
    value = os.environ.get("DPDROT_THREADS", "1")
    if not value.isdigit() or int(value) < 1:
        raise ValueError(f"DPDROT_THREADS = {value!r}: use a positive integer")
    return int(value)


def run_deck(deck: str | Path, cwd: str | Path, nprocs: int = 1, variables: dict | None = None,
             args: list[str] | None = None, timeout: float = 900, check: bool = True,
             build: Build | None = None, name: str = "in.deck",
             log: str = "log.lammps") -> subprocess.CompletedProcess:
    """Run a deck (text or path) in cwd. Returns the CompletedProcess; its .stdout holds
    the screen output. With check, a failing run raises LammpsError naming the ERROR.
    $DPDROT_THREADS > 1 runs the OpenMP styles on that many threads (-sf omp -pk omp N):
    1.43 x one thread at L = 20, 1.06 x at L = 10, where two one-thread runs side by side
    gave 1.96 x (doc/benchmarks.md, "Threads or two runs side by side"; doc/studies.md)."""
    build = build or Build.find()
    cwd = Path(cwd)
    cwd.mkdir(parents=True, exist_ok=True)
    if isinstance(deck, Path):
        deck_path = deck.resolve()
    else:
        deck_path = cwd / name
        deck_path.write_text(deck)
    cmd = mpirun_prefix(nprocs) + [str(build.lmp), "-in", str(deck_path), "-log", log]
    for key, value in (variables or {}).items():
        cmd += ["-var", str(key), str(value)]
    cmd += list(args or [])
    env = dict(os.environ)
    threads = thread_count()
    if threads > 1:
        # every /omp style: fix shardlow/rot/omp and mvv/rot/omp are the serial fixes bit for
        # bit, pair dpd/rot/omp sums each atom's forces in thread order (reproducible, not
        # the serial sum), so run_case keeps a case on the thread count it began with
        cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
        env["OMP_NUM_THREADS"] = str(threads)
    env.setdefault("OMP_NUM_THREADS", "1")
    proc = subprocess.run(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, timeout=timeout, env=env)
    if check and proc.returncode != 0:
        err = [line for line in proc.stdout.splitlines() if "ERROR" in line]
        raise LammpsError(err[0] if err else f"LAMMPS exited with {proc.returncode}",
                          proc.stdout, proc.returncode)
    return proc


def runs_dir() -> Path:
    """Where long studies keep their cases: $DPDROT_RUNS, else runs/ beside the LAMMPS
    cache ($DPDROT_CACHE, default ~/.cache/dpdrot), outside the work tree."""
    if os.environ.get("DPDROT_RUNS"):
        return Path(os.environ["DPDROT_RUNS"])
    return Path(os.environ.get("DPDROT_CACHE", Path.home() / ".cache/dpdrot")) / "runs"


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def build_identity(build: Build) -> dict:
    """What ran a case: the plugin's sha256 (the identity: a case refuses another) and the
    commit it was built from (a pinned build's BUILD.json; else the checkout's HEAD, with
    +dirty when its sources differ from it)."""
    pinned = build.path / "BUILD.json"
    if pinned.exists():
        return json.loads(pinned.read_text())
    commit = "unknown"
    try:
        commit = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], text=True,
                                capture_output=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--",
                                "src", "CMakeLists.txt"], text=True, capture_output=True).stdout
        commit += "+dirty" if dirty.strip() else ""
    except (OSError, subprocess.CalledProcessError):
        pass
    return {"plugin_sha256": _sha256(build.plugin), "commit": commit}


def pin_build(build: Build | None = None, into: Path | None = None) -> Path:
    """A copy of the build and of the committed decks, parameter sets and Python package
    for long studies (runs_dir()/builds/<commit>): a study run from it reads nothing of the
    work tree, so the tree can change while it runs. Refused when the plugin's sources
    differ from HEAD (the copy would not be the commit it names)."""
    build = build or Build.find()
    ident = build_identity(build)
    if ident["commit"].endswith("+dirty") or ident["commit"] == "unknown":
        raise RuntimeError(f"pin_build: the sources differ from HEAD ({ident['commit']}): "
                           "commit and rebuild first")
    pin = Path(into or runs_dir() / "builds" / ident["commit"][:12])
    if (pin / "build/BUILD.json").exists():
        if json.loads((pin / "build/BUILD.json").read_text()) != ident:
            raise RuntimeError(f"pin_build: {pin} holds another build of {ident['commit']}")
        return pin
    part = pin.with_name(pin.name + ".partial")
    shutil.rmtree(part, ignore_errors=True)
    (part / "build").mkdir(parents=True)
    archive = subprocess.run(["git", "-C", str(REPO), "archive", ident["commit"], "examples",
                              "potentials", "python", "scripts"], capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(part)], input=archive.stdout, check=True)
    shutil.copy2(build.plugin, part / "build/dpdrotplugin.so")
    for name in ("env.sh", "lmp"):
        text = (build.path / name).read_text().replace(str(build.path), str(pin / "build"))
        text = text.replace(str(REPO / "python"), str(pin / "python"))
        (part / "build" / name).write_text(text)
    (part / "build/lmp").chmod(0o755)
    (part / "build/BUILD.json").write_text(json.dumps(ident, indent=1) + "\n")
    part.rename(pin)
    return pin


class BuildMismatch(RuntimeError):
    """A case begun by one build was asked to continue with another."""


# Files of a case folder that are the runner's, not the deck's outputs.
_RUNNER_FILES = {"in.deck", "done", "build.json", "segment.txt", "log.segment.lammps",
                 "restart0", "restart1", "restart0.json", "restart1.json"}


def _is_output(path: Path) -> bool:
    return path.is_file() and path.name not in _RUNNER_FILES and not path.name.endswith(".tmp")


def _write_atomic(path: Path, text: str):
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def _newest_restart(path: Path) -> dict | None:
    """The newest complete restart of a case: the slot whose marker (written only after
    the restart file and the outputs it covers are complete) names the largest step."""
    best = None
    for slot in (0, 1):
        marker = path / f"restart{slot}.json"
        if not marker.exists() or not (path / f"restart{slot}").exists():
            continue
        state = json.loads(marker.read_text())
        if best is None or state["step"] > best["step"]:
            best = state
    return best


def _rewind(path: Path, state: dict):
    """The case's outputs as they were when the restart of state was written: each file
    cut to its recorded size, files made after it removed."""
    for f in path.iterdir():
        if not _is_output(f):
            continue
        size = state["sizes"].get(f.name)
        if size is None:
            f.unlink()
        elif f.stat().st_size < size:
            raise RuntimeError(f"run_case: {f} is shorter than at its restart ({size} bytes)")
        else:
            os.truncate(f, size)


def run_case(deck: Path, path: str | Path, nprocs: int = 1, segment: float = 200.0,
             timeout: float = 6 * 3600, build: Build | None = None, **variables) -> Path:
    """Run one case of a deck file in the folder path so that it survives a kill: in
    segments of `segment` time units, each a LAMMPS process started from the newest
    complete restart of the case (examples/common/resume.lmp and run_to.lmp: the deck
    reads -var restart_in, stops at -var segment_end writing -var restart_out). The two
    restart slots alternate; a slot's marker, written last, records the step and the size
    of every output, so a resumed case first cuts its outputs back to that restart and a
    killed case, resumed, ends bitwise as an uninterrupted one. `done` (the deck and its
    variables) is written when the deck has finished; a finished case with the same
    variables is skipped, a changed one (a longer time) continues from its last restart.
    The build that began a case (build.json) is the only one that may continue it.
    The repository's potentials/ and examples/ are passed as -var. Returns path."""
    build = build or Build.find()
    path = Path(path)
    path.mkdir(parents=True, exist_ok=True)
    variables = {"potentials": REPO / "potentials", "examples": REPO / "examples", **variables}
    marker, signature = path / "done", f"{Path(deck).name} {sorted(variables.items())}\n"
    if marker.exists() and marker.read_text() == signature:
        return path
    ident = build_identity(build)
    recorded = path / "build.json"
    if recorded.exists():
        begun = json.loads(recorded.read_text())
        if begun["plugin_sha256"] != ident["plugin_sha256"]:
            raise BuildMismatch(f"run_case: {path} was begun by build {begun['commit']} "
                                f"and cannot continue with {ident['commit']} (another plugin)")
        if begun.get("threads", 1) != thread_count():
            raise BuildMismatch(f"run_case: {path} was begun on {begun.get('threads', 1)} "
                                f"thread(s) and cannot continue on {thread_count()} "
                                "(DPDROT_THREADS): the threaded pair sums forces in thread "
                                "order, so the resumed case would not be the begun one")
    else:
        _write_atomic(recorded, json.dumps(dict(ident, threads=thread_count()), indent=1)
                      + "\n")
    marker.unlink(missing_ok=True)
    while True:
        state = _newest_restart(path)
        if state is None:
            for f in path.iterdir():         # a new case: nothing of an earlier start
                if _is_output(f):
                    f.unlink()
            start, slot = 0.0, 0
        else:
            _rewind(path, state)
            start, slot = state["time"], 1 - state["slot"]
        (path / f"restart{slot}.json").unlink(missing_ok=True)
        (path / "segment.txt").unlink(missing_ok=True)
        end = (math.floor(start / segment + 1e-9) + 1) * segment
        seg_vars = dict(variables, restart_in=f"restart{state['slot']}" if state else "none",
                        restart_out=f"restart{slot}", segment_end=f"{end:.10g}")
        run_deck(Path(deck), path, nprocs=nprocs, variables=seg_vars, timeout=timeout,
                 build=build, log="log.segment.lammps")
        with open(path / "log.lammps", "a") as log:
            log.write((path / "log.segment.lammps").read_text())
        said = (path / "segment.txt").read_text().split() if (path / "segment.txt").exists() else []
        if said and (path / f"restart{slot}").exists():
            step, time = int(said[1]), float(said[2])
            sizes = {f.name: f.stat().st_size for f in path.iterdir() if _is_output(f)}
            _write_atomic(path / f"restart{slot}.json", json.dumps(
                {"slot": slot, "step": step, "time": time, "sizes": sizes}) + "\n")
        if not said or said[0] == "complete":
            break
        if said[0] != "continue":
            raise RuntimeError(f"run_case: {path}/segment.txt says {' '.join(said)}")
    _write_atomic(marker, signature)
    return path


# one name for the studies written before run_case
run_resumable = run_case


def main(argv=None):
    """python3 -m dpdrot pin | case DECK PATH [NAME=VALUE ...] [--segment T] [--nprocs N]"""
    import argparse
    parser = argparse.ArgumentParser(prog="python3 -m dpdrot", description=main.__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("pin", help="copy the build and the committed decks for a long study")
    case = sub.add_parser("case", help="run one resumable case (run_case)")
    case.add_argument("deck", type=Path)
    case.add_argument("path", type=Path)
    case.add_argument("variables", nargs="*", help="NAME=VALUE, passed as -var")
    case.add_argument("--segment", type=float, default=200.0)
    case.add_argument("--nprocs", type=int, default=1)
    args = parser.parse_args(argv)
    if args.command == "pin":
        print(pin_build())
    else:
        variables = dict(v.split("=", 1) for v in args.variables)
        run_case(args.deck, args.path, nprocs=args.nprocs, segment=args.segment, **variables)


# the readers lived here before readers.py; scripts that import them from runner still work
from .readers import (loop_times, parse_thermo, read_ave_chunk, read_ave_time,  # noqa: E402,F401
                      read_dump_box, read_dump_frames, read_pair_table)
