"""ProNav's proprioceptive traversability: standardization, PCA to 2-D, s = ‖p − p_ref(g)‖₂, and the
gait–terrain ellipses whose areas rank how stable each gait is on each terrain (§III-C).

One reference per gait: s of a window walked with gait g is its distance from the mean PCA point of
g on the stable reference terrain, so that s measures the terrain and not how different the gait is
(docs/method.md "Proprioception")."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from sklearn.decomposition import PCA

from amco_cli.core.datatypes import GAITS, Gait, parse_signal
from amco_cli.core.errors import DataError, short_repr
from amco_cli.core.files import read_yaml, write_text
from amco_cli.core.terrain import TERRAIN_TYPES, Label, parse_terrain
from amco_cli.perception.features import STATS, Windows, cut_windows, feature_names, read_log

FORMAT_VERSION = 2  # 2: per-gait references (s_mean against the gait's own stable mean)


def chi2_2dof_quantile(confidence: float) -> float:
    """k² of the χ² distribution with 2 degrees of freedom: P(χ² ≤ k²) = confidence."""
    return -2.0 * math.log(1.0 - confidence)


@dataclass
class Ellipse:
    """A 2-D Gaussian of one (terrain, gait) pair in PCA space, with the mean s of its windows (s against
    the same gait's stable reference)."""

    mean: np.ndarray  # (2,)
    cov: np.ndarray  # (2, 2)
    n: int
    s_mean: float

    def area(self, k2: float) -> float:
        """Area π·k²·√det Σ of the ellipse at the confidence whose χ²₂ quantile is k²."""
        return math.pi * k2 * math.sqrt(max(float(np.linalg.det(self.cov)), 0.0))


@dataclass
class EllipseModel:
    """Standardization, PCA projection and the ellipse of every (terrain, gait) pair.

    Saved as YAML numbers so a later run projects new windows exactly as the fit did.
    """

    signals: list[str]
    stats: list[str]
    window_s: float
    hop_s: float
    reference: tuple[Label, Gait]
    ref_mean: np.ndarray  # (F,)
    scale: np.ndarray  # (F,) pooled standard deviation of each feature
    components: np.ndarray  # (2, F)
    explained_variance_ratio: np.ndarray  # (2,)
    confidence: float
    ellipses: dict[tuple[Label, Gait], Ellipse] = field(default_factory=dict)
    source: str = ""
    #: Range of the hip joints on the reference (signals, min, max: the reference gait's), and
    #: ``per_gait``: {gait: {min, max}} on the reference terrain, for the vibration cost (§V-C).
    hip_reference: dict | None = None

    # ---- fitting -----------------------------------------------------------------------------
    @classmethod
    def fit(
        cls,
        windows: Windows,
        signals: list[str],
        stats: list[str],
        window_s: float,
        hop_s: float,
        reference: tuple[Label, Gait] = (Label.STABLE, Gait.TROT),
        confidence: float = 0.95,
        seed: int = 0,
    ) -> EllipseModel:
        """Fit standardization on the reference windows, PCA on all windows, one ellipse per pair."""
        x = windows.features
        if len(x) == 0:
            raise DataError("no proprio windows to fit (logs too short for one window?)")
        ref_mask = (windows.terrain == int(reference[0])) & (windows.gait == reference[1].value)
        if ref_mask.sum() < 3:
            raise DataError(
                f"need at least 3 windows of the reference ({reference[0].name.lower()}, "
                f"{reference[1].value}) to standardize against, found {int(ref_mask.sum())}"
            )
        names = feature_names(signals, stats)
        scale = _pooled_scale(x, names)
        ref_mean = x[ref_mask].mean(axis=0)
        z = (x - ref_mean) / scale
        pca = PCA(n_components=2, random_state=seed).fit(z)
        model = cls(
            signals=list(signals),
            stats=list(stats),
            window_s=float(window_s),
            hop_s=float(hop_s),
            reference=reference,
            ref_mean=ref_mean,
            scale=scale,
            components=pca.components_.copy(),
            explained_variance_ratio=pca.explained_variance_ratio_.copy(),
            confidence=float(confidence),
        )
        p = model.project(x)
        masks = {}
        for terrain in TERRAIN_TYPES:
            for gait in GAITS:
                mask = (windows.terrain == int(terrain)) & (windows.gait == gait.value)
                if mask.sum() >= 3:
                    masks[(terrain, gait)] = mask
                    pts = p[mask]
                    cov = np.cov(pts, rowvar=False)
                    if not _positive_definite(cov):  # the loader would refuse it: say which features are why
                        flat = [n for n, sd in zip(names, x[mask].std(axis=0), strict=True) if not sd > 0]
                        why = f"; constant there: {_some(flat)}" if flat else ""
                        raise DataError(
                            f"the fitted data: the {int(mask.sum())} windows of ({terrain.name.lower()}, "
                            f"{gait.value}) do not spread over the 2-D PCA plane, so their ellipse is degenerate"
                            f"{why} (log more varied walking there, or drop those features)")
                    model.ellipses[(terrain, gait)] = Ellipse(
                        mean=pts.mean(axis=0), cov=cov, n=int(mask.sum()), s_mean=math.nan
                    )
        for (terrain, gait), mask in masks.items():  # s of every pair from its gait's stable reference
            model.ellipses[(terrain, gait)].s_mean = float(model.s(x[mask], gait).mean())
        model.check_complete("the fitted data")
        try:  # what is written must be what the loader reads: its own checks, on the very numbers saved
            cls.from_dict(yaml.safe_load(yaml.safe_dump(model.to_dict(), sort_keys=False)))
        except (KeyError, TypeError, ValueError, OverflowError) as exc:
            raise DataError(f"the fitted data: the model would not load ({exc}); nothing written") from None
        return model

    def check_complete(self, where: str) -> None:
        """Every terrain type needs at least one gait's ellipse, or its cost is undefined."""
        for terrain in TERRAIN_TYPES:
            if not any(t == terrain for t, _ in self.ellipses):
                raise DataError(f"{where}: no ellipse for terrain {terrain.name.lower()} (need at least one gait)")

    # ---- projection --------------------------------------------------------------------------
    @property
    def feature_names(self) -> list[str]:
        """Names of the feature vector's entries."""
        return feature_names(self.signals, self.stats)

    def standardize(self, features: np.ndarray) -> np.ndarray:
        """Features relative to the stable reference's mean, in pooled standard deviations."""
        return (np.asarray(features, dtype=float) - self.ref_mean) / self.scale

    def project(self, features: np.ndarray) -> np.ndarray:
        """(…, F) features → (…, 2) PCA points p; the reference's mean maps to the origin."""
        return self.standardize(features) @ self.components.T

    def origin(self, gait: Gait | str | None) -> np.ndarray:
        """p_ref(g): mean PCA point of ``gait`` on the stable reference terrain (the PCA origin, i.e. the
        standardization reference, for ``None`` or a gait never walked on the reference terrain)."""
        if gait is not None:
            e = self.ellipses.get((self.reference[0], Gait.parse(gait)))
            if e is not None:
                return e.mean
        return np.zeros(2)

    def s(self, features: np.ndarray, gait: Gait | str | None = None) -> np.ndarray:
        """s = ‖p − p_ref(g)‖₂: how far a window walked with ``gait`` feels from the same gait on stable
        ground (bigger = less stable). ``gait=None``: against the standardization reference (ProNav's s)."""
        return np.linalg.norm(self.project(features) - self.origin(gait), axis=-1)

    # ---- areas -------------------------------------------------------------------------------
    @property
    def k2(self) -> float:
        """χ²₂ quantile of the ellipse confidence."""
        return chi2_2dof_quantile(self.confidence)

    def area(self, terrain: Label | int | str, gait: Gait | str) -> float:
        """Area of the (terrain, gait) ellipse; KeyError if that pair was not fitted."""
        key = (_terrain(terrain), Gait.parse(gait))
        if key not in self.ellipses:
            raise KeyError(f"no ellipse for ({key[0].name.lower()}, {key[1].value})")
        return self.ellipses[key].area(self.k2)

    def gaits_for(self, terrain: Label | int | str) -> list[Gait]:
        """Gaits fitted on a terrain."""
        t = _terrain(terrain)
        return [g for g in GAITS if (t, g) in self.ellipses]

    def best_gait(self, terrain: Label | int | str) -> Gait:
        """Eq. 2: the gait with the smallest ellipse area on this terrain."""
        return min(self.gaits_for(terrain), key=lambda g: self.area(terrain, g))

    def min_area(self, terrain: Label | int | str) -> float:
        """min over gaits of the ellipse area (eq. 1's per-pixel term)."""
        return self.area(terrain, self.best_gait(terrain))

    def typical_s(self, terrain: Label | int | str, gait: Gait | str | None = None) -> float:
        """Mean s (against the gait's own stable reference) of the windows of this terrain walked with
        ``gait`` (default: the terrain's best gait); NaN if that pair was not fitted."""
        t = _terrain(terrain)
        e = self.ellipses.get((t, self.best_gait(t) if gait is None else Gait.parse(gait)))
        return math.nan if e is None else e.s_mean

    def typical_feel(self, terrain: Label | int | str) -> float:
        """A terrain type's typical s that picks no gait (issue 41, decision 3): s̄_τ = Σ_g w_g·s̄(τ, g) over the
        gaits fitted on τ, w_g ∝ 1/Ar(τ, g). Continuous in the areas, so two gaits that swap places in a near-tie
        of areas move it by little, where the best gait's s̄ (``typical_s(τ)``) jumps to the other gait's."""
        t = _terrain(terrain)
        gaits = self.gaits_for(t)
        inv = np.array([1.0 / max(self.area(t, g), 1e-300) for g in gaits])
        s = np.array([self.ellipses[(t, g)].s_mean for g in gaits])
        return float(np.dot(inv / inv.sum(), s))

    def hip_range(self, gait: Gait | str | None = None) -> tuple[np.ndarray, np.ndarray] | None:
        """[min, max] of each hip joint walking ``gait`` on the stable reference terrain (``None``: the
        reference gait's, the literal §V-C reading); None if the model has no such range."""
        ref = self.hip_reference
        if not ref:
            return None
        if gait is not None and Gait.parse(gait) != self.reference[1]:
            per = (ref.get("per_gait") or {}).get(Gait.parse(gait).value)
            if per is None:
                return None
            return np.asarray(per["min"], dtype=float), np.asarray(per["max"], dtype=float)
        return np.asarray(ref["min"], dtype=float), np.asarray(ref["max"], dtype=float)

    # ---- persistence -------------------------------------------------------------------------
    def to_dict(self) -> dict:
        """Plain numbers for YAML."""
        ells = []
        for (terrain, gait), e in sorted(self.ellipses.items(), key=lambda kv: (kv[0][0], kv[0][1].value)):
            ells.append(
                {
                    "terrain": terrain.name.lower(),
                    "gait": gait.value,
                    "mean": [float(v) for v in e.mean],
                    "cov": [[float(v) for v in row] for row in e.cov],
                    "n": e.n,
                    "s_mean": e.s_mean,
                    "area": self.area(terrain, gait),
                }
            )
        return {
            "format": "amco-ellipses",
            "version": FORMAT_VERSION,
            "source": self.source,
            "signals": self.signals,
            "stats": self.stats,
            "window_s": self.window_s,
            "hop_s": self.hop_s,
            "reference": {"terrain": self.reference[0].name.lower(), "gait": self.reference[1].value},
            "confidence": self.confidence,
            "ref_mean": [float(v) for v in self.ref_mean],
            "scale": [float(v) for v in self.scale],
            "components": [[float(v) for v in row] for row in self.components],
            "explained_variance_ratio": [float(v) for v in self.explained_variance_ratio],
            "ellipses": ells,
            "hip_reference": self.hip_reference,
        }

    def save(self, path: str | Path) -> None:
        """Write the model as YAML, atomically."""
        header = "# AMCO gait–terrain ellipse model (amco fit-ellipses). Areas are informative;\n"
        header += "# they are recomputed from cov and confidence on load.\n"
        write_text(path, header + yaml.safe_dump(self.to_dict(), sort_keys=False))

    @classmethod
    def load(cls, path: str | Path) -> EllipseModel:
        """Read a model written by ``save``; any missing or malformed field is a DataError."""
        path = Path(path)
        if not path.exists():
            raise DataError(f"{path}: ellipse model not found")
        data = read_yaml(path)  # safe, bounded in size and aliases, UTF-8
        if not isinstance(data, dict) or data.get("format") != "amco-ellipses":
            raise DataError(f"{path}: not an AMCO ellipse model (expected format: amco-ellipses)")
        if data.get("version") != FORMAT_VERSION:
            raise DataError(
                f"{path}: ellipse model version {data.get('version')!r}, expected {FORMAT_VERSION} (per-gait "
                "references); refit it with amco fit-ellipses"
            )
        try:
            model = cls.from_dict(data)
        except KeyError as exc:
            raise DataError(f"{path}: missing field {short_repr(exc.args[0], 40)}") from None
        except (TypeError, ValueError, OverflowError) as exc:
            raise DataError(f"{path}: malformed ellipse model ({exc})") from None
        model.check_complete(str(path))
        return model

    @classmethod
    def from_dict(cls, data: dict) -> EllipseModel:
        """The model of ``to_dict``'s numbers, every field checked: KeyError naming a missing one, ValueError or
        TypeError one that is malformed (what ``load`` reports, and ``fit`` checks before anything is written)."""
        if not isinstance(data, dict):
            raise TypeError("expected a mapping")
        for key in ("signals", "stats"):
            names = data[key]
            if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
                raise ValueError(f"{key} must be a non-empty list of names")
            twice = next((n for i, n in enumerate(names) if n in names[:i]), None)
            if twice is not None:
                raise ValueError(f"{key}: {short_repr(twice, 40)} is given twice")
        for st in data["stats"]:
            if st not in STATS:
                raise ValueError(f"stats: unknown statistic {short_repr(st, 40)} (expected one of {', '.join(STATS)})")
        for sig in data["signals"]:
            parse_signal(sig)  # ValueError naming it
        nf = len(data["signals"]) * len(data["stats"])
        model = cls(
            signals=[str(s) for s in data["signals"]],
            stats=[str(s) for s in data["stats"]],
            window_s=float(data["window_s"]),
            hop_s=float(data["hop_s"]),
            reference=(parse_terrain(data["reference"]["terrain"]), Gait.parse(data["reference"]["gait"])),
            ref_mean=_vector(data["ref_mean"], nf, "ref_mean"),
            scale=_vector(data["scale"], nf, "scale"),
            components=np.array(data["components"], dtype=float).reshape(2, nf),
            explained_variance_ratio=_vector(data["explained_variance_ratio"], 2, "explained_variance_ratio"),
            confidence=float(data["confidence"]),
            source=str(data.get("source", "")),
            hip_reference=_hip_reference(data.get("hip_reference")),
        )
        if np.any(model.scale <= 0):
            raise ValueError("scale must be positive")
        if not 0.0 < model.confidence < 1.0:
            raise ValueError("confidence must be in (0, 1)")
        for name, v in (("window_s", model.window_s), ("hop_s", model.hop_s)):
            if not (math.isfinite(v) and v > 0):  # 0, −3 or NaN would drop proprioception from every frame
                raise ValueError(f"{name} must be a positive number of seconds, got {v}")
        if not np.all(np.isfinite(model.components)):
            raise ValueError("components must be finite")
        if not isinstance(data["ellipses"], list):
            raise ValueError("ellipses must be a list")
        for i, e in enumerate(data["ellipses"]):
            if not isinstance(e, dict):
                raise ValueError(f"ellipses[{i}] must be a mapping")
            missing = next((k for k in ("terrain", "gait", "mean", "cov", "n", "s_mean") if k not in e), None)
            if missing is not None:
                raise KeyError(f"ellipses[{i}].{missing}")
            key = (parse_terrain(e["terrain"]), Gait.parse(e["gait"]))
            if key in model.ellipses:
                raise ValueError(f"ellipses[{i}]: a second entry for ({key[0].name.lower()}, {key[1].value})")
            cov = np.array(e["cov"], dtype=float).reshape(2, 2)
            if not _positive_definite(cov):
                raise ValueError(f"ellipses[{i}].cov must be a finite, symmetric, positive-definite 2×2 matrix")
            if not math.isfinite(float(e["s_mean"])):
                raise ValueError(f"ellipses[{i}].s_mean must be finite")
            model.ellipses[key] = Ellipse(
                mean=_vector(e["mean"], 2, f"ellipses[{i}].mean"),
                cov=cov,
                n=int(e["n"]),
                s_mean=float(e["s_mean"]),
            )
        return model


#: |x| of a feature past which its squares overflow (its spread cannot be computed): 1e150² is near float64's end
FEATURE_MAX = 1e150


def _some(names: list[str], k: int = 3) -> str:
    """The first ``k`` names, and how many more."""
    return ", ".join(names[:k]) + (f" and {len(names) - k} more" if len(names) > k else "")


def _pooled_scale(x: np.ndarray, names: list[str]) -> np.ndarray:
    """Each feature's spread over all windows (pooled), not over the reference alone: a feature that barely varies
    while trotting straight on concrete (a hip's mean angle) would otherwise turn any turn or speed change into
    hundreds of standard deviations. A constant feature (no spread float64 resolves: none, or under 1e-12 of its
    size) gets scale 1 and adds nothing; values too large to square, or fewer than 2 features that vary (the
    ellipses are 2-D), are a DataError naming the features: the loader would refuse what the fit wrote."""
    with np.errstate(all="ignore"):
        if not np.all(np.isfinite(x)):
            bad = [n for n, ok in zip(names, np.isfinite(x).all(axis=0), strict=True) if not ok]
            raise DataError(f"the fitted data: feature {_some(bad)} is not finite in some window (the log's values are "
                            f"too large to take its statistic; at most {FEATURE_MAX:g})")
        size = np.abs(x).max(axis=0)
        big = [n for n, v in zip(names, size, strict=True) if v > FEATURE_MAX]
        if big:
            raise DataError(f"the fitted data: feature {_some(big)} reaches {size.max():.3g}, too large to "
                            f"standardize (at most {FEATURE_MAX:g}); check the log's units")
        scale = x.std(axis=0)
    varies = (scale > 0) & (scale > 1e-12 * size)
    if varies.sum() < 2:
        flat = [n for n, v in zip(names, varies, strict=True) if not v]
        what = "no feature varies" if not varies.any() else \
            f"only {names[int(np.flatnonzero(varies)[0])]} varies"
        raise DataError(f"the fitted data: {what} over the windows (constant, or differences below float64's "
                        f"resolution: {_some(flat)}); at least 2 must vary for the 2-D ellipses")
    return np.where(varies, scale, 1.0)


def _positive_definite(cov: np.ndarray) -> bool:
    """Finite, symmetric and positive-definite: an ellipse the loader reads."""
    with np.errstate(all="ignore"):
        return bool(np.all(np.isfinite(cov)) and np.allclose(cov, cov.T) and np.all(np.linalg.eigvalsh(cov) > 0))


def _hip_reference(data: object) -> dict | None:
    if data is None:
        return None
    if not isinstance(data, dict) or not {"signals", "min", "max"} <= set(data):
        raise ValueError("hip_reference needs signals, min and max")
    n = len(data["signals"])
    out: dict = {
        "signals": [str(x) for x in data["signals"]],
        "min": _vector(data["min"], n, "hip_reference.min").tolist(),
        "max": _vector(data["max"], n, "hip_reference.max").tolist(),
    }
    per = data.get("per_gait")
    if per is not None:
        if not isinstance(per, dict):
            raise ValueError("hip_reference.per_gait must map gaits to {min, max}")
        out["per_gait"] = {
            Gait.parse(g).value: {
                "min": _vector(r["min"], n, f"hip_reference.per_gait.{g}.min").tolist(),
                "max": _vector(r["max"], n, f"hip_reference.per_gait.{g}.max").tolist(),
            }
            for g, r in per.items()
        }
    return out


def _vector(values: object, n: int, name: str) -> np.ndarray:
    arr = np.array(values, dtype=float).reshape(-1)
    if arr.shape != (n,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must hold {n} finite numbers")
    return arr


def _terrain(value: Label | int | str) -> Label:
    if isinstance(value, str):
        return parse_terrain(value)
    return Label(int(value))


def log_files(paths: list[str | Path]) -> list[Path]:
    """CSV logs named directly or found (recursively) in folders."""
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(p.rglob("*.csv"))
            if not found:
                raise DataError(f"{p}: no .csv proprio logs in this folder")
            out.extend(found)
        elif p.is_file():
            out.append(p)
        else:
            raise DataError(f"{p}: no such file or folder")
    return out


def collect_windows(paths: list[Path], signals: list[str], stats: list[str], window_s: float, hop_s: float) -> Windows:
    """Labelled windows of every log, concatenated."""
    parts = [cut_windows(read_log(p, signals, labelled=True), window_s, hop_s, stats) for p in paths]
    return Windows(
        np.concatenate([w.features for w in parts]),
        np.concatenate([w.terrain for w in parts]),
        np.concatenate([w.gait for w in parts]),
        np.concatenate([w.t_end for w in parts]),
        np.concatenate([w.source for w in parts]),
    )
