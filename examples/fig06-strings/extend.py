#!/usr/bin/python3
"""Run the dense-state cases of extended.EXTENDED on to their longer strain with the
pinned build that began them (only that build may continue a case,
dpdrot.runner.run_case).

  /usr/bin/python3 examples/fig06-strings/extend.py PIN_DIR [tags]
  (PIN_DIR: ~/.cache/dpdrot/runs/builds/<pin>; tags: a comma-separated subset of
  EXTENDED, all by default)

The cases, their deck and their runner are the pin's (its study.plan, its in.fig06, its
dpdrot), so each continues from its newest restart with only the run length changed (to
this tree's EXTENDED strain, extended.run_time); every other variable, the frame interval
included, is the one the case began with. Cases another build began are left alone."""

import importlib.util
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main(pin_dir, tags=None):
    extended = load("dense_extended", HERE / "extended.py")
    wanted = set(tags.split(",")) if tags else set(extended.EXTENDED)
    unknown = wanted - set(extended.EXTENDED)
    if unknown:
        raise SystemExit(f"extend: {', '.join(sorted(unknown))} not in extended.EXTENDED")
    pin = Path(pin_dir).resolve()
    sys.path[:0] = [str(pin / "python"), str(pin / "examples/fig06-strings")]
    theirs = load("dense_study_pin", pin / "examples/fig06-strings/study.py")
    from dpdrot.params import D0, R_COLLOID            # the pin's, as all below
    from dpdrot.runner import Build, build_identity, run_case
    from dpdrot.study import study_dir
    out = study_dir("fig06-study")
    plugin = build_identity(Build.find())["plugin_sha256"]
    for c in theirs.plan():
        name = theirs.tag(c)
        if name not in wanted:
            continue
        begun = out / name / "build.json"
        if not begun.exists() or json.loads(begun.read_text())["plugin_sha256"] != plugin:
            print(f"  {name}: not begun by this pin's build, left alone")
            continue
        strain = extended.EXTENDED[name]
        c = dict(c, time=extended.run_time(c["Pe"] * D0 / R_COLLOID**2, strain))
        print(f"  {name}: on to {c['time']:g} time units (strain {strain:g}), a frame every"
              f" {c['every']}")
        run_case(pin / "examples/fig06-strings/in.fig06", out / name, segment=200.0,
                 mode="full", **c)


if __name__ == "__main__":
    main(*sys.argv[1:])
