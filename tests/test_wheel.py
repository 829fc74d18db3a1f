"""A built wheel runs outside the checkout (issue 12): configs, scenarios, models and sample data come from it.

The module builds the wheel from a copy of the checkout, installs it into a fresh venv and runs ``amco``
from a temporary folder, with neither ``PYTHONPATH`` nor ``AMCO_HOME`` set. The venv has no system
site-packages; a ``.pth`` file lends it the directories of the running environment for the dependencies
(torch, pybullet, ...), as plain paths: their ``.pth`` files, the editable install's import hook among
them, are not run, so code or data missing from the wheel cannot be borrowed from the checkout.
About 35 s on 2 shared cores; ``pytest -m "not wheel"`` deselects it.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import site
import subprocess
import sys
import venv
from dataclasses import dataclass
from pathlib import Path

import pytest

from .conftest import ROOT

#: one pytest-xdist worker runs this module: the wheel is built and installed once
pytestmark = [pytest.mark.wheel, pytest.mark.xdist_group("wheel")]

#: What a copy of the checkout leaves out (builds, caches, run outputs).
IGNORE = shutil.ignore_patterns(".git", "build", "dist", "*.egg-info", "__pycache__", "*.pyc", ".*_cache",
                                ".hypothesis", ".venv", "runs")
RESOURCE_DIRS = ("configs", "models", "datasets")


@dataclass(frozen=True)
class Installed:
    """A venv holding the built wheel, and where its code and resources are."""

    python: Path
    amco: Path
    package: Path  #: the imported amco_cli folder
    resources: Path  #: what amco_cli.core.resources.project_root() resolves to
    cwd: Path  #: an empty folder outside the checkout to run from
    env: dict[str, str]

    def run(self, *args: str) -> subprocess.CompletedProcess:
        """``amco ARGS`` as a user of the installed wheel runs it."""
        return subprocess.run([str(self.amco), *args], cwd=self.cwd, env=self.env, capture_output=True, text=True,
                              timeout=120)


def _clean_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AMCO_HOME", "PYTHONHOME")}
    return env | {"PYTHONNOUSERSITE": "1", "PIP_NO_INDEX": "1", "PIP_DISABLE_PIP_VERSION_CHECK": "1"}


def _dependency_dirs() -> list[str]:
    """The running environment's site directories, where the dependencies are."""
    return [d for d in dict.fromkeys([*site.getsitepackages(), site.getusersitepackages()]) if Path(d).is_dir()]


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> Installed:
    """Build the wheel (no network: the running setuptools), install it into a fresh venv."""
    tmp = tmp_path_factory.mktemp("wheel")
    env = _clean_env()
    src = tmp / "src"
    shutil.copytree(ROOT, src, ignore=IGNORE)  # building in place would leave build/ and *.egg-info behind
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w",
                    str(tmp / "dist"), str(src)], check=True, env=env, capture_output=True, timeout=300)
    (wheel,) = (tmp / "dist").glob("amco-*.whl")

    venv.create(tmp / "venv", with_pip=False)
    bindir = "Scripts" if os.name == "nt" else "bin"
    python = tmp / "venv" / bindir / ("python.exe" if os.name == "nt" else "python")
    purelib = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                             check=True, env=env, capture_output=True, text=True).stdout.strip()
    (Path(purelib) / "_amco_test_dependencies.pth").write_text("\n".join(_dependency_dirs()) + "\n")
    subprocess.run([str(python), "-m", "pip", "install", "--no-deps", "-q", str(wheel)], check=True, env=env,
                   capture_output=True, timeout=300)

    cwd = tmp / "elsewhere"
    cwd.mkdir()
    probe = "import amco_cli; from amco_cli.core.resources import project_root; print(amco_cli.__file__); " \
            "print(project_root())"
    out = subprocess.run([str(python), "-c", probe], cwd=cwd, env=env, check=True, capture_output=True, text=True)
    package_file, resources = out.stdout.split("\n")[:2]
    amco = tmp / "venv" / bindir / ("amco.exe" if os.name == "nt" else "amco")
    return Installed(python, amco, Path(package_file).parent, Path(resources), cwd, env)


def test_the_venv_imports_the_wheel_and_its_resources(installed: Installed) -> None:
    venv_dir = installed.python.parent.parent
    assert installed.package.is_relative_to(venv_dir), installed.package  # not the checkout's amco_cli
    assert installed.resources == installed.package / "data"
    for name in RESOURCE_DIRS:  # every file of configs/, models/ and datasets/ shipped
        assert _files(installed.resources, name) == _files(ROOT, name), name
    for backend in ("amco_pybullet", "amco_spot", "amco_replay"):
        pkg = installed.package.parent / backend
        assert (pkg / "__init__.py").is_file()
        for data in (ROOT / "backends" / backend).rglob("*"):
            if data.suffix in (".yaml", ".msg"):
                assert (pkg / data.relative_to(ROOT / "backends" / backend)).is_file(), data


def _files(root: Path, folder: str) -> set[Path]:
    return {p.relative_to(root) for p in (root / folder).rglob("*") if p.is_file() and "__pycache__" not in p.parts}


def _no_checkout_paths(*files: Path) -> None:
    for f in files:
        assert str(ROOT) not in f.read_text(), f"{f} names the checkout"


def test_navigate(installed: Installed) -> None:
    out = installed.cwd / "nav"
    proc = installed.run("navigate", "--scenario", "flat", "--time-limit", "2", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["method"] == "amco" and m["outcome"] == "stopped"  # amco: the shipped segmenter, blur net, ellipses
    _no_checkout_paths(out / "config.yaml")


def _readme_costmaps_line() -> list[str]:
    """The README's own cost-map command on the shipped sample walk, as a user copies it."""
    import shlex

    (line,) = [ln for ln in (ROOT / "README.md").read_text().splitlines()
               if ln.startswith("amco costmaps --images datasets/sample_scenes/")]
    return shlex.split(line)[1:]


def test_the_readmes_costmaps_line_runs_from_any_folder(installed: Installed) -> None:
    walk = installed.resources / "datasets" / "sample_scenes"
    out = installed.cwd / "costmaps"
    args = _readme_costmaps_line()
    assert "datasets/sample_scenes/rgb" in args  # relative: resolved to the shipped data, not to the cwd
    proc = installed.run(*args, "--no-panels", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.DictReader((out / "summary.csv").open()))
    assert len(rows) == len(list((walk / "rgb").glob("*.png"))) > 0
    assert len(list((out / "maps").glob("*.npy"))) == len(rows)
    _no_checkout_paths(out / "run.yaml", out / "config.yaml")


def test_eval_scenarios_quick(installed: Installed) -> None:
    out = installed.cwd / "eval"
    proc = installed.run("eval", "scenarios", "--quick", "--methods", "inbuilt", "--scenarios", "flat", "--trials",
                         "1", "--workers", "1", "--set", "episode.time_limit_s=2", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    (rec,) = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert rec["error"] is None and rec["method"] == "inbuilt" and rec["scenario"] == "flat"
    assert (out / "report.md").is_file() and (out / "results.csv").is_file()
    _no_checkout_paths(out / "config.yaml", out / "eval.yaml")


def test_paths_names_the_installed_data(installed: Installed) -> None:
    proc = installed.run("paths")
    assert proc.returncode == 0, proc.stderr
    assert f"resources: {installed.resources} (the installed package)" in proc.stdout
    assert f"datasets/  {installed.resources / 'datasets'}" in proc.stdout
