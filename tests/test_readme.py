"""The README stays true by itself (issue 43, item 2): its scenario list is configs/scenarios/, every ``amco …``
line of its code blocks parses against the CLI's own options (without running), the commands table names the
commands and options that exist, what it says takes ``--config`` does, and it carries no hand-written test count
or suite time (those are measured, with a date, in docs/performance.md)."""

from __future__ import annotations

import re
import shlex
from typing import Any

import pytest

from amco_cli.app.cli import command

from .conftest import ROOT

README = (ROOT / "README.md").read_text(encoding="utf-8")


def cli_commands(group: Any = None, path: tuple[str, ...] = ()) -> dict[tuple[str, ...], Any]:
    """Every leaf command of ``amco``, by its words (``("eval", "sweep")``)."""
    group = group if group is not None else command()
    out: dict[tuple[str, ...], Any] = {}
    for name, cmd in group.commands.items():
        if hasattr(cmd, "commands"):
            out.update(cli_commands(cmd, (*path, name)))
        else:
            out[(*path, name)] = cmd
    return out


def options(cmd: Any) -> set[str]:
    return {o for p in cmd.params for o in (*p.opts, *p.secondary_opts)}


def code_lines(text: str) -> list[str]:
    """The ``amco …`` command lines of the fenced code blocks: continuations joined, comments and what comes
    before ``&&`` (``pip install -e . &&``) dropped."""
    found = []
    for block in re.findall(r"^```[a-z]*\n(.*?)^```", text, flags=re.MULTILINE | re.DOTALL):
        for line in block.replace("\\\n", " ").splitlines():
            line = line.split(" #", 1)[0].strip()
            for part in re.split(r"&&|;", line):
                if part.strip().startswith("amco "):
                    found.append(part.strip())
    return found


def _protected(ctx: Any) -> list[str]:
    """A group context's subcommand words (``protected_args``; ``_protected_args`` in the click typer carries)."""
    return list(getattr(ctx, "protected_args", None) or getattr(ctx, "_protected_args", None) or [])


def parse(line: str) -> None:
    """Parse one command line with the real command objects, as ``amco`` would, without invoking it."""
    args = shlex.split(line)[1:]
    group = command()
    ctx = group.make_context("amco", list(args), resilient_parsing=False)
    cmd, rest = group, _protected(ctx) + ctx.args
    while hasattr(cmd, "commands"):
        name, sub, rest = cmd.resolve_command(ctx, rest)
        assert sub is not None, f"no command {name!r}"
        ctx = sub.make_context(name, list(rest), parent=ctx)
        cmd, rest = sub, _protected(ctx) + ctx.args
    assert not rest, f"left over: {rest}"


LINES = code_lines(README)


def test_the_readme_has_command_lines():
    assert len(LINES) >= 6 and any(line.startswith("amco navigate") for line in LINES)


@pytest.mark.parametrize("line", LINES)
def test_every_readme_command_line_parses(line):
    parse(line)


def test_a_wrong_option_would_be_caught():
    with pytest.raises(Exception, match="No such option"):
        parse("amco navigate --scenario scenario1 --time-limt 240")
    with pytest.raises(Exception, match=r"No such command|no command"):
        parse("amco evaluate scenarios")


def test_the_commands_table_names_what_exists():
    rows = re.findall(r"^\| `amco ([^`]+)`", README, flags=re.MULTILINE)
    named: dict[tuple[str, ...], set[str]] = {}
    for row in rows:
        words = tuple(re.match(r"[a-z][a-z-]*(?: [a-z][a-z-]*)*", row).group(0).split())  # type: ignore[union-attr]
        named[words] = set(re.findall(r"--[a-z][a-z-]*", row))
    cli = cli_commands()
    assert set(named) == set(cli), "README's commands table against the CLI"
    for words, opts in named.items():
        unknown = opts - options(cli[words])
        assert not unknown, f"amco {' '.join(words)}: the README names {sorted(unknown)}, which it does not take"


def test_what_takes_config_is_what_the_readme_says():
    without = {" ".join(w) for w, c in cli_commands().items() if "--config" not in options(c)}
    for sentence in re.findall(r"Every command[^.]*?`--config FILE`", README.replace("\n", " ")):
        exempt = set(re.findall(r"`amco ([a-z -]+)`", sentence))
        assert exempt == without, f"{sentence!r}: the commands without --config are {sorted(without)}"
    assert re.search(r"Every command[^.]*?`--config FILE`", README.replace("\n", " "))


def test_the_scenario_list_is_configs_scenarios():
    text = README.replace("\n", " ")
    m = re.search(r"\(`configs/scenarios/`:(.*?)\) lay out", text)
    assert m, "README: the scenario list `(configs/scenarios/: …) lay out` is gone"
    names: set[str] = set()
    for stem, lo, hi in re.findall(r"`([a-z_]+?)(\d+)`–`\1(\d+)`", m.group(1)):  # `scenario1`–`scenario4`
        names |= {f"{stem}{k}" for k in range(int(lo), int(hi) + 1)}
    names |= set(re.findall(r"`([a-z_][a-z0-9_]*)`", m.group(1)))
    shipped = {p.stem for p in (ROOT / "configs" / "scenarios").glob("*.yaml")}
    assert names - shipped == set() and shipped - names == set(), (
        f"README lists {sorted(names - shipped)} not shipped; leaves out {sorted(shipped - names)}")


def test_no_hand_written_test_count_or_suite_time():
    text = README.replace("\n", " ")
    assert not re.search(r"\b\d+ tests\b", text), "a test count in the README goes stale: say 'the suite'"
    for sentence in re.split(r"(?<=[.;])\s", text):
        if re.search(r"\bsuite\b", sentence) and "tool suite" not in sentence:
            assert not re.search(r"\d+(\.\d+)?\s*(min|minutes|s)\b", sentence), (
                f"a suite time in the README: {sentence!r} (measured times go in docs/performance.md with a date)")
