"""The words on a sweep figure's x axis: what the swept dotted paths set, with its unit ("firm layer under the deep
mud (m)"), so a reader of the figure need not know the scenario schema (issue 44); a path it has no words for is
shown as it is."""

from __future__ import annotations

import re

#: a patch's physics values: (words, unit); the ranges and meanings are the scenario schema's (docs/scenarios.md)
PHYSICS_WORDS = {
    "soil_depth": ("firm layer under {where}", "m"),
    "friction": ("friction of {where}", ""),
    "stiffness": ("ground stiffness of {where}", "N/m"),
    "damping": ("ground damping of {where}", "N·s/m"),
    "drag": ("drag of {where}", ""),
    "drag_height": ("drag height of {where}", "m"),
    "bumps": ("bumps of {where}", "m"),
    "bump_scale": ("bump scale of {where}", "m"),
    "snag": ("snag of {where}", "N"),
}

_PATCH = re.compile(r"^patches\.([^.]+)\.physics\.([^.]+)$")
_PROFILE = re.compile(r"^lighting\.profile\.(\d+)\.1$")


def _patch_name(name: str) -> str:
    """'deep-mud' → 'the deep mud', 'bog-1' → 'bog 1' (a numbered patch needs no article)."""
    words = name.replace("-", " ").replace("_", " ")
    return words if re.search(r"\d$", words) else f"the {words}"


def _and(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def axis_label(params: list[str]) -> str:
    """The x axis of a sweep over ``params`` (every path set to the same value), in words with its unit."""
    patches = [_PATCH.match(p) for p in params]
    if params and all(patches) and len({m.group(2) for m in patches}) == 1 and patches[0].group(2) in PHYSICS_WORDS:
        words, unit = PHYSICS_WORDS[patches[0].group(2)]
        text = words.format(where=_and([_patch_name(m.group(1)) for m in patches]))
        return f"{text} ({unit})" if unit else text
    points = [_PROFILE.match(p) for p in params]
    if params and all(points):
        n = [m.group(1) for m in points]
        return f"light at the profile's point{'s' if len(n) > 1 else ''} {_and(n)} (lux)"
    if params == ["lighting.lux"]:
        return "light (lux)"
    return ", ".join(params)
