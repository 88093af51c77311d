"""The plugin loads into the LAMMPS that setup built and registers its styles."""

from dpdrot import run_deck

STYLES = ["pair style plugin dpd/rot", "pair style plugin dpd/rot/omp",
          "pair style plugin exp/colloid", "pair style plugin exp/colloid/omp",
          "fix style plugin mvv/rot", "fix style plugin shardlow/rot",
          "fix style plugin reneighbor/shear",
          "fix style plugin mvv/rot/omp", "fix style plugin shardlow/rot/omp",
          "compute style plugin pressure/rot", "compute style plugin pressure/rot/types",
          "compute style plugin stress/rot/atom"]


def test_plugin_load_and_list(build, tmp_path):
    out = run_deck(f"plugin load {build.plugin}\nplugin list\n", tmp_path).stdout
    for style in STYLES:
        assert style in out, out


def test_launcher_works_from_any_directory(build, tmp_path):
    # bare file name: build/lmp puts the build directory on the library path
    out = run_deck("plugin load dpdrotplugin.so\nplugin list\n", tmp_path / "elsewhere").stdout
    assert STYLES[0] in out


def test_launcher_under_mpirun(build, tmp_path):
    out = run_deck(f"plugin load {build.plugin}\nplugin list\n", tmp_path, nprocs=2).stdout
    assert "pair style plugin dpd/rot" in out
