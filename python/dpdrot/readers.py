"""Readers of LAMMPS output (logs, dumps, pair_write tables, fix ave/time and ave/chunk
files) and of the examples' CSV files: every file format the package parses, in one place."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np


def loop_times(text: str) -> list[float]:
    """LAMMPS's "Loop time" of every run in a log or screen output, in order."""
    return [float(t) for t in re.findall(r"Loop time of ([0-9.eE+-]+) on", text)]


def list_builds(text: str) -> int:
    """LAMMPS's "Neighbor list builds" of the last run in a log or screen output."""
    return int(re.findall(r"^Neighbor list builds = (\d+)", text, re.M)[-1])


def parse_thermo(text: str) -> list[dict[str, np.ndarray]]:
    """Thermo blocks of a LAMMPS log or screen output, one dict per run."""
    runs = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if re.match(r"^\s*Step\s", line):
            keys = line.split()
            rows = []
            i += 1
            while i < len(lines):
                parts = lines[i].split()
                if len(parts) != len(keys):
                    break
                try:
                    rows.append([float(p) for p in parts])
                except ValueError:
                    break
                i += 1
            arr = np.array(rows, dtype=float).reshape(-1, len(keys))
            runs.append({k: arr[:, n] for n, k in enumerate(keys)})
        else:
            i += 1
    return runs


def kept_outputs(steps) -> list[int]:
    """The indices of the outputs that belong to the trajectory, given their steps in file
    order: a step not beyond the previous output's supersedes every earlier output from
    that step on (a case resumed from its restart writes again the outputs from the
    restart's step: dpdrot.runner.run_case)."""
    keep: list[int] = []
    for i, step in enumerate(steps):
        while keep and steps[keep[-1]] >= step:
            keep.pop()
        keep.append(i)
    return keep


def _dump_steps(lines) -> list[int]:
    return [int(lines[i + 1]) for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]


def read_dump_steps(path) -> np.ndarray:
    """The steps of a dump's frames that belong to the trajectory (those read_dump_frames
    keeps: kept_outputs)."""
    steps = _dump_steps(Path(path).read_text().splitlines())
    return np.array([steps[k] for k in kept_outputs(steps)], dtype=int)


def read_dump_frames(path, columns):
    """All frames of an id-sorted 'custom' dump as an array (frames, atoms, len(columns));
    a repeated step supersedes the frames from it on (kept_outputs)."""
    frames = []
    with open(path) as fh:
        lines = fh.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
        if lines[i].startswith("ITEM: ATOMS"):
            names = lines[i].split()[2:]
            idx = [names.index(c) for c in columns]
            block = np.array([lines[i + 1 + k].split() for k in range(n)], dtype=float)
            frames.append(block[:, idx])
            i += n
        i += 1
    steps = _dump_steps(lines)
    if len(steps) == len(frames):
        frames = [frames[k] for k in kept_outputs(steps)]
    return np.array(frames)


def read_dump_box(path):
    """Box lengths (3,) of the first frame of an orthogonal-box dump."""
    with open(path) as fh:
        lines = [fh.readline() for _ in range(9)]
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: BOX BOUNDS"))
    return np.array([float(b.split()[1]) - float(b.split()[0]) for b in lines[k + 1:k + 4]])


def read_dump_cells(path):
    """The periodic cell (dpdrot.structure.Cell: lengths, tilts, lower corner) of every
    frame of a dump, orthogonal or triclinic (the bounds of a tilted box are those of its
    bounding box, with the tilts as third column: LAMMPS's format); frames as in
    read_dump_frames."""
    from .structure import Cell
    out = []
    with open(path) as fh:
        lines = iter(fh.read().splitlines())
    for line in lines:
        if line.startswith("ITEM: BOX BOUNDS"):
            rows = [next(lines).split() for _ in range(3)]
            bounds = [(float(r[0]), float(r[1])) for r in rows]
            tilted = "xy" in line.split()
            out.append(Cell.from_bounds(bounds, [float(r[2]) for r in rows]) if tilted
                       else Cell.from_bounds(bounds))
    with open(path) as fh:
        steps = _dump_steps(fh.read().splitlines())
    return [out[k] for k in kept_outputs(steps)] if len(steps) == len(out) else out


def read_pair_table(path, keyword=None):
    """(r, energy, force) of a pair_write table; the last section, or the one named keyword
    (pair_write appends to an existing file)."""
    sections, current, name = {}, None, None
    for line in Path(path).read_text().splitlines():
        parts = line.split()
        if not parts or line.startswith("#"):
            continue
        if len(parts) == 1 and not parts[0][0].isdigit():
            name, current = parts[0], []
            sections[name] = current
        elif len(parts) == 4 and current is not None:
            current.append([float(p) for p in parts[1:]])
    if not sections:
        raise ValueError(f"no pair_write table in {path}")
    data = np.array(sections[keyword if keyword else name])
    return data[:, 0], data[:, 1], data[:, 2]


def read_ave_time(path):
    """(columns, data) of a scalar/vector `fix ave/time` file: the column names from its
    last comment line and one row per output step (a step not beyond the previous row's
    supersedes the rows from it on, as in read_ave_chunk)."""
    names, rows = [], []
    for line in Path(path).read_text().splitlines():
        if line.startswith("#"):
            names = line[1:].split()
        elif line.strip():
            rows.append([float(p) for p in line.split()])
    if not rows:
        raise ValueError(f"no data rows in {path}")
    return names, np.array([rows[k] for k in kept_outputs([r[0] for r in rows])])


def read_ave_chunk(path):
    """(steps, columns, data) of a `fix ave/chunk` file (or of `fix ave/time mode vector`);
    data has shape (outputs, chunks, columns) with the column names of its third comment
    line. A file appended to by a run continued from a restart (`append`) can repeat the
    steps an interrupted run wrote after that restart: an output whose step is not beyond
    the previous one supersedes every earlier output from its step on (the continued run's
    outputs are the ones that belong to the trajectory)."""
    lines = Path(path).read_text().splitlines()
    comments = [l for l in lines if l.startswith("#")]
    if len(comments) < 3:
        raise ValueError(f"{path} is not a fix ave/chunk file")
    names = comments[2][1:].split()
    steps, frames, i = [], [], 0
    body = [l for l in lines if not l.startswith("#") and l.strip()]
    while i < len(body):
        head = body[i].split()
        step, nchunk = int(head[0]), int(head[1])
        steps.append(step)
        frames.append(np.array([body[i + 1 + k].split() for k in range(nchunk)], dtype=float))
        i += nchunk + 1
    keep = kept_outputs(steps)
    return np.array(steps)[keep], names, np.array([frames[k] for k in keep])


def read_last_dump(path):
    """id-sorted array of the last frame of a 'custom' dump, every column."""
    lines = Path(path).read_text().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    return np.array([[float(v) for v in l.split()] for l in lines[start + 1:]])


def read_csv(path):
    """{column name: array} of a CSV file with a header line (the examples' figNN.csv):
    numeric columns as float arrays, others as arrays of strings."""
    lines = [l for l in Path(path).read_text().splitlines() if l.strip()]
    names = lines[0].split(",")
    cells = [l.split(",") for l in lines[1:]]
    if any(len(c) != len(names) for c in cells):
        raise ValueError(f"{path}: a row does not have the {len(names)} columns of the header")
    out = {}
    for k, name in enumerate(names):
        column = [c[k] for c in cells]
        try:
            out[name] = np.array([float(v) if v else np.nan for v in column])
        except ValueError:
            out[name] = np.array(column)
    return out


def rows_by(data, *keys):
    """The rows of read_csv's columns keyed by the values of the named columns: {(value,
    ...): {column: value}} (numeric keys as floats)."""
    out = {}
    for k in range(len(data[keys[0]])):
        key = tuple(data[name][k] if isinstance(data[name][k], str) else float(data[name][k])
                    for name in keys)
        out[key] = {name: column[k] for name, column in data.items()}
    return out
