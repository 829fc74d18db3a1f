#!/usr/bin/env bash
# Install AMCO as a user does and run it: a fresh venv, torch at its pin first (the local CPU wheel), then
# the wheel built and installed with dependency resolution and no extras, then `amco --version`, a 3-second simulated
# episode, the README's quick-start line as written (exit 0, the goal reached) and the README's cost-map line, each
# from an empty folder outside the checkout.
# Part of .ci/run; it catches an import that no dependency declares (issue 30: typer 0.29 stopped bringing click,
# and `.[dev]` hid it because ray brings it). Usage: bash tools/check_user_install.sh [VENV_DIR]
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
venv_dir="${1:-$work/venv}"
trap 'rm -rf "$work"' EXIT
start=$SECONDS
python3 -m venv "$venv_dir"
py="$venv_dir/bin/python"
export PIP_DISABLE_PIP_VERSION_CHECK=1
"$py" -m pip install -q "torch==2.13.0"
# a copy of the checkout, so that the build leaves no build/ or *.egg-info in it
src="$work/src"
mkdir "$src"
git -C "$repo" ls-files -z --cached --others --exclude-standard | (cd "$repo" && xargs -0 cp --parents -t "$src" 2>/dev/null || true)
"$py" -m pip wheel -q --no-deps -w "$work/dist" "$src"  # the wheel a user is given (build isolation, from PyPI)
wheel="$(ls "$work"/dist/amco-*.whl)"
"$py" -m pip install -q "$wheel"  # with dependency resolution, no extras
installed=$((SECONDS - start))
amco="$venv_dir/bin/amco"
cd "$work" && mkdir elsewhere && cd elsewhere
"$amco" --version
"$amco" navigate --scenario flat --time-limit 3 --out nav > nav.log 2>&1 || { cat nav.log; exit 1; }
tail -2 nav.log
# The README's quick start as written (issue 43, item 1): its `amco …` line after the install, on the installed wheel;
# it must exit 0 and print the outcome the README states ("reached the goal").
quick="$(awk '/^## Quick start/{q=1} q && /^pip install -e \. && amco /{sub(/^pip install -e \. && /, ""); print; exit}' \
    "$repo/README.md")"
[ -n "$quick" ] || { echo "README: no 'pip install -e . && amco …' line in the Quick start"; exit 1; }
echo "quick start: $quick"
rc=0
"$venv_dir/bin/"$quick > quick.log 2>&1 || rc=$?  # word-split on purpose: the line as the README writes it
grep -q "reached the goal" quick.log && [ "$rc" -eq 0 ] || { cat quick.log; echo "quick start: rc $rc"; exit 1; }
grep "reached the goal" quick.log
"$amco" costmaps --images datasets/sample_scenes/rgb --labels datasets/sample_scenes/labels \
    --proprio datasets/sample_scenes/proprio.csv --no-panels --out costmaps > costmaps.log 2>&1 || { cat costmaps.log; exit 1; }
tail -1 costmaps.log
"$py" -c "import click" 2>/dev/null && echo "note: click is installed (brought by a dependency)" || true
echo "user install: installed in ${installed} s, checked in $((SECONDS - start)) s"
