"""Run LAMMPS decks with the DPD-ROT plugin (the readers of their output are in readers.py).

The build directory comes from $DPDROT_BUILD, else <repo>/build. Decks are run
through build/lmp (which sets the library path), optionally under mpirun.
"""

from __future__ import annotations

import os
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


def run_deck(deck: str | Path, cwd: str | Path, nprocs: int = 1, variables: dict | None = None,
             args: list[str] | None = None, timeout: float = 900, check: bool = True,
             build: Build | None = None, name: str = "in.deck") -> subprocess.CompletedProcess:
    """Run a deck (text or path) in cwd. Returns the CompletedProcess; its .stdout holds
    the screen output. With check, a failing run raises LammpsError naming the ERROR."""
    build = build or Build.find()
    cwd = Path(cwd)
    cwd.mkdir(parents=True, exist_ok=True)
    if isinstance(deck, Path):
        deck_path = deck.resolve()
    else:
        deck_path = cwd / name
        deck_path.write_text(deck)
    cmd = mpirun_prefix(nprocs) + [str(build.lmp), "-in", str(deck_path), "-log", "log.lammps"]
    for key, value in (variables or {}).items():
        cmd += ["-var", str(key), str(value)]
    cmd += list(args or [])
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    proc = subprocess.run(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, timeout=timeout, env=env)
    if check and proc.returncode != 0:
        err = [line for line in proc.stdout.splitlines() if "ERROR" in line]
        raise LammpsError(err[0] if err else f"LAMMPS exited with {proc.returncode}",
                          proc.stdout, proc.returncode)
    return proc


def run_resumable(deck: Path, path: str | Path, nprocs: int = 1, timeout: float = 6 * 3600,
                  **variables) -> Path:
    """Run a deck file in path unless the same deck with the same variables has finished
    there (its `done` marker holds both), so that an interrupted study resumes where it
    stopped; the repository's potentials/ and examples/ are passed as -var. Returns path."""
    path = Path(path)
    variables = {"potentials": REPO / "potentials", "examples": REPO / "examples", **variables}
    marker, signature = path / "done", f"{Path(deck).name} {sorted(variables.items())}\n"
    if marker.exists() and marker.read_text() == signature:
        return path
    run_deck(Path(deck), path, nprocs=nprocs, variables=variables, timeout=timeout)
    marker.write_text(signature)
    return path


# the readers lived here before readers.py; scripts that import them from runner still work
from .readers import (loop_times, parse_thermo, read_ave_chunk, read_ave_time,  # noqa: E402,F401
                      read_dump_box, read_dump_frames, read_pair_table)
