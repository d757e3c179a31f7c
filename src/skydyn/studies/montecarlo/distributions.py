"""The distribution of an uncertain jump parameter: its parameters, checks, sampling and support.

Each uncertain :class:`~skydyn.spec.JumpSpec` field gets a :class:`Distribution`, built with its
class methods or read from a scenario file's ``[montecarlo]`` table
(:func:`~skydyn.studies.montecarlo.settings.parse_montecarlo`). :func:`check_support` refuses,
before any jump runs, a distribution that can draw a value outside its field's valid range.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from dataclasses import field as dataclass_field

import numpy as np
from numpy.typing import NDArray

from ...checks import LARGEST_FLOAT, ParameterError
from ...io.units import DIMENSIONS
from ...spec import FIELDS, JumpSpec, numeric_fields

__all__ = ["DISTRIBUTIONS", "MAX_SIGMA", "TAIL_SDS", "Distribution", "check_support", "field_unit", "suggest"]

#: The distributions and the parameters each takes (in the field's units; ``sigma`` is of ln x).
DISTRIBUTIONS: dict[str, tuple[str, ...]] = {
    "normal": ("mean", "sd"),
    "truncnormal": ("mean", "sd", "low", "high"),
    "uniform": ("low", "high"),
    "lognormal": ("median", "sigma", "mean", "sd"),
    "triangular": ("low", "mode", "high"),
    "choice": ("values", "weights"),
}

#: The widest lognormal [sigma of ln x]: 8 sigma out its values already span a factor of e^40
#: (2e17) either way, wider than any physical parameter's uncertainty.
MAX_SIGMA = 5.0

#: The tails of a normal or lognormal are checked this many standard deviations out: a sample
#: beyond has probability 1.2e-15 (two-sided), so a study of 1e9 samples draws one with odds of
#: about one in a million.
TAIL_SDS = 8.0

#: The settings of a ``[montecarlo]`` table besides its distributions (for suggestions).
_SETTINGS = ("samples", "seed", "thresholds", "wind_levels")


@dataclass(frozen=True)
class Distribution:
    """The distribution of one numeric :class:`~skydyn.spec.JumpSpec` field, in SI units.

    Build one with the class methods, or from a scenario file with :func:`parse_montecarlo`.

    Parameters
    ----------
    field : str
        The field (one of :func:`skydyn.spec.numeric_fields`).
    kind : str
        One of :data:`DISTRIBUTIONS`.
    parameters : dict
        Its parameters in SI units (see the class methods).
    values, weights : tuple of float
        For ``"choice"``: the values and their probabilities (normalised; equal when empty).
    """

    field: str
    kind: str
    parameters: Mapping[str, float] = dataclass_field(default_factory=dict)
    values: tuple[float, ...] = ()
    weights: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        if self.field not in numeric_fields():
            raise ParameterError(
                f"montecarlo parameter = {self.field!r} is not a numeric parameter" + suggest(self.field)
            )
        if self.kind not in DISTRIBUTIONS:
            known = ", ".join(DISTRIBUTIONS)
            raise ParameterError(
                f"montecarlo.{self.field}.distribution = {self.kind!r} is not one of: {known}"
            )
        p = dict(self.parameters)
        where = f"montecarlo.{self.field}"
        for name, value in p.items():
            if not math.isfinite(value):
                raise ParameterError(f"{where}.{name} = {value!r} is not a finite number")
        if self.kind in ("normal", "truncnormal") and not p.get("sd", 0.0) > 0.0:
            raise ParameterError(f"{where}.sd = {p.get('sd')!r} must be positive")
        if self.kind == "truncnormal":
            low, high = p.get("low", -math.inf), p.get("high", math.inf)
            if "low" not in p and "high" not in p:
                raise ParameterError(f"{where}: a truncnormal needs low, high or both")
            if not low < high:
                raise ParameterError(f"{where}: low = {low:g} must be below high = {high:g}")
        if self.kind == "uniform" and not p["low"] < p["high"]:
            raise ParameterError(f"{where}: low = {p['low']:g} must be below high = {p['high']:g}")
        if self.kind in ("uniform", "triangular") and not math.isfinite(p["high"] - p["low"]):
            raise ParameterError(
                f"{where}: high - low = {p['high']:g} - ({p['low']:g}) is wider than a float holds "
                f"({LARGEST_FLOAT:.3g}); give bounds inside the parameter's valid range"
            )
        if self.kind == "truncnormal":
            self._check_window(where, p)
        if self.kind == "triangular" and not (p["low"] <= p["mode"] <= p["high"] and p["low"] < p["high"]):
            raise ParameterError(
                f"{where}: need low <= mode <= high and low < high, "
                f"got {p['low']:g}, {p['mode']:g}, {p['high']:g}"
            )
        if self.kind == "lognormal" and not (p["median"] > 0.0 and p["sigma"] > 0.0):
            raise ParameterError(f"{where}: a lognormal needs median > 0 and sigma > 0")
        if self.kind == "lognormal" and p["sigma"] > MAX_SIGMA:
            raise ParameterError(
                f"{where}.sigma = {p['sigma']:.4g} (of ln x) is outside the valid range (0, {MAX_SIGMA:g}]: "
                f"{TAIL_SDS:g} sigma out its values span a factor of exp({TAIL_SDS * p['sigma']:.3g}); "
                "for a mean and sd of x, check that sd is not many times the mean"
            )
        if self.kind == "choice":
            if not self.values:
                raise ParameterError(f"{where}.values: give at least one value")
            if self.weights and (
                len(self.weights) != len(self.values)
                or any(not (math.isfinite(w) and w >= 0.0) for w in self.weights)
                or not sum(self.weights) > 0.0
            ):
                raise ParameterError(
                    f"{where}.weights: give one non-negative weight per value "
                    f"({len(self.values)}), not all zero"
                )

    def _check_window(self, where: str, p: Mapping[str, float]) -> None:
        """Refuse a truncated normal whose window lies in a tail the normal all but never reaches.

        Such a window ([200, 300] kg about a mean of 80 kg and an sd of 1 kg) is a slip (a mean or
        a bound in another unit): every sample would sit at its near end.
        """
        low = (p.get("low", -math.inf) - p["mean"]) / p["sd"]
        high = (p.get("high", math.inf) - p["mean"]) / p["sd"]
        near = low if low > 0.0 else -high if high < 0.0 else 0.0
        if near > TAIL_SDS:
            unit = field_unit(self.field)
            side = "above" if low > 0.0 else "below"
            bound = "low" if low > 0.0 else "high"
            raise ParameterError(
                f"{where} = {self.describe()}: its window starts {near:.3g} sd {side} the mean "
                f"({bound} = {p[bound]:.6g} {unit}, mean = {p['mean']:.6g} {unit}, sd = {p['sd']:.6g} "
                f"{unit}), where a normal has probability below 1e-15; the valid range is a window "
                f"within {TAIL_SDS:g} sd of the mean: check the units of mean, sd, low and high"
            )

    # -- constructors --------------------------------------------------------------------------

    @classmethod
    def normal(cls, name: str, mean: float, sd: float) -> Distribution:
        """Normal with ``mean`` and standard deviation ``sd`` (field units)."""
        return cls(name, "normal", {"mean": mean, "sd": sd})

    @classmethod
    def truncnormal(
        cls, name: str, mean: float, sd: float, low: float | None = None, high: float | None = None
    ) -> Distribution:
        """A normal of ``mean`` and ``sd`` conditioned on ``low <= x <= high`` (either may be left open)."""
        p = {"mean": mean, "sd": sd}
        if low is not None:
            p["low"] = low
        if high is not None:
            p["high"] = high
        return cls(name, "truncnormal", p)

    @classmethod
    def uniform(cls, name: str, low: float, high: float) -> Distribution:
        """Uniform on [low, high)."""
        return cls(name, "uniform", {"low": low, "high": high})

    @classmethod
    def lognormal(cls, name: str, median: float, sigma: float) -> Distribution:
        """Lognormal: ln x is normal with mean ln(``median``) and standard deviation ``sigma`` [-].

        ``sigma`` is dimensionless: x is within a factor exp(sigma) of the median two times in
        three. See :meth:`lognormal_mean_sd` to give the mean and standard deviation of x instead.
        """
        return cls(name, "lognormal", {"median": median, "sigma": sigma})

    @classmethod
    def lognormal_mean_sd(cls, name: str, mean: float, sd: float) -> Distribution:
        """Lognormal with mean ``mean`` and standard deviation ``sd`` of x itself (field units).

        sigma^2 = ln(1 + sd^2 / mean^2) and median = mean / sqrt(1 + sd^2 / mean^2).
        """
        if not (mean > 0.0 and sd > 0.0):
            raise ParameterError(f"montecarlo.{name}: a lognormal needs mean > 0 and sd > 0")
        # sqrt(1 + (sd/mean)^2) as a hypotenuse: no overflow for an sd of 1e200 times the mean.
        root = math.hypot(1.0, sd / mean)
        sigma = math.sqrt(2.0 * math.log(root))
        if sigma > MAX_SIGMA:
            unit = field_unit(name)
            raise ParameterError(
                f"montecarlo.{name}.sd = {sd:.6g} {unit} is {sd / mean:.3g} times the mean ({mean:.6g} "
                f"{unit}): the lognormal's sigma of ln x would be {sigma:.3g}, outside the valid range "
                f"(0, {MAX_SIGMA:g}] (sd at most {math.sqrt(math.expm1(MAX_SIGMA**2)):.3g} times the mean)"
            )
        return cls.lognormal(name, mean / root, sigma)

    @classmethod
    def triangular(cls, name: str, low: float, mode: float, high: float) -> Distribution:
        """Triangular on [low, high] with its peak at ``mode``."""
        return cls(name, "triangular", {"low": low, "mode": mode, "high": high})

    @classmethod
    def choice(cls, name: str, values: Sequence[float], weights: Sequence[float] = ()) -> Distribution:
        """One of ``values``, with probabilities proportional to ``weights`` (equal when not given)."""
        return cls(name, "choice", {}, tuple(float(v) for v in values), tuple(float(w) for w in weights))

    # -- sampling --------------------------------------------------------------------------------

    def sample(self, generator: np.random.Generator, size: int) -> NDArray[np.float64]:
        """``size`` draws from ``generator`` (SI units)."""
        p = self.parameters
        if self.kind == "normal":
            return generator.normal(p["mean"], p["sd"], size)
        if self.kind == "uniform":
            return generator.uniform(p["low"], p["high"], size)
        if self.kind == "triangular":
            return generator.triangular(p["low"], p["mode"], p["high"], size)
        if self.kind == "lognormal":
            return p["median"] * np.exp(p["sigma"] * generator.standard_normal(size))
        if self.kind == "choice":
            weights = np.asarray(self.weights) / sum(self.weights) if self.weights else None
            return np.asarray(self.values)[generator.choice(len(self.values), size, p=weights)]
        # Truncated normal by inversion of the normal CDF between the bounds. The interval is
        # mirrored into the lower tail, where the CDF keeps full relative precision, so that a far
        # upper tail (low = mean + 6 sd) is sampled as exactly as a near one.
        from scipy.special import ndtr, ndtri

        low = (p.get("low", -math.inf) - p["mean"]) / p["sd"]
        high = (p.get("high", math.inf) - p["mean"]) / p["sd"]
        sign = -1.0 if low > 0.0 else 1.0
        a, b = (-high, -low) if sign < 0.0 else (low, high)
        cdf_a, cdf_b = ndtr(a), ndtr(b)
        z = ndtri(cdf_a + generator.uniform(0.0, 1.0, size) * (cdf_b - cdf_a))
        return p["mean"] + p["sd"] * sign * np.clip(np.nan_to_num(z, nan=a), a, b)

    def typical(self) -> float:
        """A value the distribution gives (its mean, median, mode or first value; SI)."""
        p = self.parameters
        if self.kind == "choice":
            return self.values[0]
        if self.kind == "truncnormal":
            return min(max(p["mean"], p.get("low", -math.inf)), p.get("high", math.inf))
        if self.kind == "uniform":
            return p["low"] / 2.0 + p["high"] / 2.0
        return p[{"normal": "mean", "lognormal": "median", "triangular": "mode"}[self.kind]]

    def describe(self) -> str:
        """A short description, e.g. ``"normal(mean=86.18, sd=4.536)"`` (SI)."""
        if self.kind == "choice":
            text = ", ".join(f"{v:g}" for v in self.values)
            weights = f"; weights {', '.join(f'{w:g}' for w in self.weights)}" if self.weights else ""
            return f"choice({text}{weights})"
        return f"{self.kind}(" + ", ".join(f"{k}={v:.6g}" for k, v in self.parameters.items()) + ")"


def field_unit(name: str) -> str:
    """The SI unit of field ``name`` as printed (deg for an angle)."""
    return DIMENSIONS[FIELDS[name].dimension].si_label  # type: ignore[index]


def _support(d: Distribution) -> list[tuple[float, str]]:
    """The ends of the values ``d`` draws (an unbounded tail: TAIL_SDS out), with how each is reached."""
    p = d.parameters
    if d.kind == "choice":
        return [(v, f"the value {v:.6g}") for v in d.values]
    if d.kind in ("uniform", "triangular"):
        return [(p["low"], "low"), (p["high"], "high")]
    if d.kind == "lognormal":
        return [
            (p["median"] * math.exp(-TAIL_SDS * p["sigma"]), f"median * exp(-{TAIL_SDS:g} sigma)"),
            (p["median"] * math.exp(min(TAIL_SDS * p["sigma"], 700.0)), f"median * exp({TAIL_SDS:g} sigma)"),
        ]
    low = p.get("low", p["mean"] - TAIL_SDS * p["sd"])
    high = p.get("high", p["mean"] + TAIL_SDS * p["sd"])
    return [
        (low, "low" if "low" in p else f"mean - {TAIL_SDS:g} sd"),
        (high, "high" if "high" in p else f"mean + {TAIL_SDS:g} sd"),
    ]


def check_support(base: JumpSpec, distributions: Sequence[Distribution]) -> None:
    """Raise, before any jump runs, if a distribution can draw a value outside its field's valid range.

    Each end of the support (an unbounded tail :data:`TAIL_SDS` standard deviations out) is
    tried in ``base``, and where that fails in ``base`` with the other distributions' typical
    values (fields that only mean something together, a wind's speed and direction from a calm
    base); the message names the truncated form to use instead.
    """
    typical = {d.field: d.typical() for d in distributions}
    for d in distributions:
        unit = field_unit(d.field)
        for value, reached in _support(d):
            try:
                if not math.isfinite(value):
                    raise ParameterError(f"{d.field} = {value!r} is not a finite number")
                _try_value(base, d.field, value, typical)
            except (ValueError, OSError) as error:
                if d.kind in ("normal", "lognormal", "truncnormal"):
                    mean = d.typical()
                    sd = d.parameters.get("sd", mean * d.parameters.get("sigma", 0.0))
                    hint = (
                        f"; use a truncnormal inside the valid range, e.g. {{ distribution = "
                        f'"truncnormal", mean = {mean:.6g}, sd = {sd:.6g}, low = ..., high = ... }}'
                    )
                else:
                    hint = "; keep its values inside the valid range"
                raise ParameterError(
                    f"montecarlo.{d.field} = {d.describe()} can draw {value:.6g} {unit} ({reached}), "
                    f"where {error}{hint}"
                ) from None


def _try_value(base: JumpSpec, name: str, value: float, typical: dict[str, float]) -> None:
    """Build ``base`` with ``name = value`` (else with the others typical too); raise the first error."""
    try:
        base.replace(**{name: value}).to_scenario()
    except (ValueError, OSError):
        if len(typical) < 2:
            raise
        try:
            base.replace(**{**typical, name: value}).to_scenario()
        except (ValueError, OSError):
            pass
        else:
            return
        raise


def suggest(name: str) -> str:
    """A message's tail for an unknown name: the nearest field or setting, else the valid fields."""
    candidates = [*numeric_fields(), *_SETTINGS]
    close = difflib.get_close_matches(name, candidates, n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else f"; valid: {', '.join(numeric_fields())}"
