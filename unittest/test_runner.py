"""Studies that survive a kill (dpdrot.runner.run_case): a short resumable case killed at
random moments and at the moments of its writes (a torn restart, torn outputs, the gap
between a segment's end and its marker), resumed each time, ends with outputs and a final
state bitwise equal to those of the same case run without interruption; a case begun by one
build refuses another."""

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import REPO
from dpdrot.readers import read_ave_time
from dpdrot.runner import BuildMismatch, build_identity, run_case

# A solvent box of 375 particles under the production integrator: 6 time units in segments
# of 1 (six LAMMPS processes), an ave/time file and a dump that span the segments, and the
# final state at full precision.
DECK = """include ${examples}/common/suspension_init.lmp
variable L index 5
if "${restart_in} != none" then "include ${examples}/common/resumed.lmp" &
  else "include ${examples}/common/solvent.lmp"
include ${examples}/common/integrator.lmp
compute ts all temp
fix temps all ave/time 5 10 50 c_ts c_ts[4] ${out_mode} temps.dat format " %.17g"
dump d all custom 100 atoms.dump id x y z vx vy vz
dump_modify d sort id append ${dump_append} format float %.17g
variable run_to equal ${time}
include ${examples}/common/run_to.lmp
write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz &
  modify sort id format float %.17g
include ${examples}/common/case_end.lmp
"""
TIME, SEGMENT = 6, 1.0
OUTPUTS = ("temps.dat", "atoms.dump", "final.dump")
# random kills, each at a moment drawn over 15-60 % of what is left of an uninterrupted
# case's duration after the (re)start (of the whole duration, late kills would miss a case
# near its end, and whether three landed was chance: it failed in 2 of 4 runs that day)
RANDOM_KILLS = 6
# set by hand: at least half the kills land while the case runs, and at least two resumes
# start from a restart, for the test to exercise resuming
MIN_LANDED_KILLS, MIN_RESUMES = RANDOM_KILLS // 2, 2


def deck_file(tmp_path):
    path = tmp_path / "in.resumable"
    path.write_text(DECK)
    return path


def runner_command(deck, case):
    return [sys.executable, "-m", "dpdrot", "case", str(deck), str(case),
            f"time={TIME}", "--segment", str(SEGMENT)]


def runner_env(build):
    return dict(os.environ, PYTHONPATH=str(REPO / "python"), DPDROT_BUILD=str(build.path),
                OMP_NUM_THREADS="1")


def run_killed(deck, case, build, delay):
    """Start the runner as a process group and SIGKILL the group after delay seconds;
    True if it was still running then."""
    proc = subprocess.Popen(runner_command(deck, case), env=runner_env(build),
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        proc.wait(timeout=delay)
        return False
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        return True


def finish(deck, case, build):
    subprocess.run(runner_command(deck, case), env=runner_env(build), check=True,
                   stdin=subprocess.DEVNULL, capture_output=True, timeout=600)


def newest_marker(case):
    markers = [json.loads(p.read_text()) for p in case.glob("restart?.json")]
    return max(markers, key=lambda m: m["step"]) if markers else None


def assert_same_outputs(case, reference):
    for name in OUTPUTS:
        assert (case / name).read_bytes() == (reference / name).read_bytes(), \
            f"{name} of the resumed case differs from the uninterrupted one"


@pytest.fixture(scope="module")
def reference(build, tmp_path_factory):
    """The uninterrupted case and its wall time."""
    tmp = tmp_path_factory.mktemp("runner")
    deck = deck_file(tmp)
    case = tmp / "reference"
    start = time.monotonic()
    finish(deck, case, build)
    return deck, case, time.monotonic() - start


def test_uninterrupted_case_runs_in_segments(reference):
    deck, case, _ = reference
    assert (case / "done").exists()
    marker = newest_marker(case)
    assert marker["step"] == round(TIME / 0.005)
    log = (case / "log.lammps").read_text()
    # one LAMMPS process per segment, the first building, the others reading a restart
    assert log.count("Reading restart file") == TIME / SEGMENT - 1
    steps = [int(line.split()[0]) for line in (case / "temps.dat").read_text().splitlines()
             if not line.startswith("#")]
    assert steps == list(range(50, round(TIME / 0.005) + 1, 50))


def test_random_kills_resume_bitwise(build, reference, tmp_path):
    deck, ref, duration = reference
    case = tmp_path / "killed"
    rng = random.Random(20261222)
    killed, resumed_from = 0, set()
    for _ in range(4 * RANDOM_KILLS):
        marker = newest_marker(case) if case.exists() else None
        if marker:
            resumed_from.add(marker["step"])
        left = 1.0 - (marker["step"] / round(TIME / 0.005) if marker else 0.0)
        killed += run_killed(deck, case, build, rng.uniform(0.15, 0.6) * left * duration)
        if killed == RANDOM_KILLS or (case / "done").exists():
            break
    finish(deck, case, build)
    assert killed >= MIN_LANDED_KILLS, "too few kills landed while the case ran"
    assert len(resumed_from) >= MIN_RESUMES, "too few kills were resumed from a restart"
    assert_same_outputs(case, ref)


def test_torn_writes_resume_bitwise(build, reference, tmp_path):
    """What a kill leaves during each write: a half-written restart in the slot being
    written (its marker already removed), outputs written past the restart, a partial
    line, and a complete segment whose marker was never written."""
    deck, ref, duration = reference
    case = tmp_path / "torn"
    # stop after the third segment: kill right after its marker appears
    proc = subprocess.Popen(runner_command(deck, case), env=runner_env(build),
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 10 * duration + 60
    while time.monotonic() < deadline:
        marker = newest_marker(case) if case.exists() else None
        if marker and marker["step"] >= 3 * round(SEGMENT / 0.005):
            break
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    marker = newest_marker(case)
    assert marker is not None
    other = 1 - marker["slot"]
    # a torn restart in the other slot (the segment after it was writing it) ...
    (case / f"restart{other}.json").unlink(missing_ok=True)
    (case / f"restart{other}").write_bytes(b"LammpS RestartT torn" * 7)
    # ... and outputs past the restart, cut mid-line and mid-frame
    with open(case / "temps.dat", "a") as fh:
        fh.write("99999 0.99 0.0")
    with open(case / "atoms.dump", "a") as fh:
        fh.write("ITEM: TIMESTEP\n99999\nITEM: NUMBER OF ATOMS\n19")
    (case / "final.dump").write_text("ITEM: TIMESTEP\n")
    finish(deck, case, build)
    assert_same_outputs(case, ref)

    # a segment that ended without its marker: the next run repeats it from the older slot
    gap = tmp_path / "gap"
    shutil.copytree(case, gap)
    (gap / "done").unlink()
    newest = newest_marker(gap)
    (gap / f"restart{newest['slot']}.json").unlink()
    finish(deck, gap, build)
    assert_same_outputs(gap, ref)
    assert "Reading restart file" in (gap / "log.segment.lammps").read_text()


def test_a_case_refuses_another_build(build, reference, tmp_path):
    deck, ref, _ = reference
    case = tmp_path / "other-build"
    case.mkdir()
    other = dict(build_identity(build), plugin_sha256="0" * 64, commit="0123456789ab")
    (case / "build.json").write_text(json.dumps(other))
    with pytest.raises(BuildMismatch, match="0123456789ab"):
        run_case(deck, case, build=build, segment=SEGMENT, time=TIME)
    # the same build continues its own case (a finished one: nothing more to run, its
    # outputs the same but for the header fix ave/time writes when it opens its file)
    same = tmp_path / "same-build"
    shutil.copytree(ref, same)
    (same / "done").unlink()
    run_case(deck, same, build=build, segment=SEGMENT, time=TIME)
    assert (same / "done").exists()
    assert (same / "atoms.dump").read_bytes() == (ref / "atoms.dump").read_bytes()
    assert (read_ave_time(same / "temps.dat")[1] == read_ave_time(ref / "temps.dat")[1]).all()


def test_a_threaded_case_resumes_bitwise_and_keeps_its_threads(build, reference, tmp_path):
    """$DPDROT_THREADS: a case on two OpenMP threads (-sf omp -pk omp 2) run in two halves
    ends bitwise as an uninterrupted two-thread case (the threaded pair's force sums are in
    thread order: reproducible, not the serial ones), and refuses to continue on one."""
    deck, ref, _ = reference
    threaded = dict(runner_env(build), DPDROT_THREADS="2", OMP_WAIT_POLICY="passive")

    def run(case, t, env):
        return subprocess.run([sys.executable, "-m", "dpdrot", "case", str(deck), str(case),
                               f"time={t}", "--segment", str(SEGMENT)], env=env,
                              stdin=subprocess.DEVNULL, capture_output=True, text=True,
                              timeout=600)
    whole, halves = tmp_path / "whole", tmp_path / "halves"
    assert run(whole, TIME, threaded).returncode == 0
    assert "package omp 2" in (whole / "log.lammps").read_text()
    assert run(halves, TIME // 2, threaded).returncode == 0
    serial = run(halves, TIME, runner_env(build))
    assert serial.returncode != 0 and "begun on 2 thread(s)" in serial.stderr
    assert run(halves, TIME, threaded).returncode == 0
    assert_same_outputs(halves, whole)
