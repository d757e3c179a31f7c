"""Unit text as people type it, read by pint's own parser inside bounds.

The spellings pint does not read (``sq ft``, ``ft²``, ``deg F``) are rewritten first; then
pint's tokenizer and expression tree read the text, with bounds on its length, characters,
parentheses, numbers and powers, so that hostile text is refused at once; the unit names
come out as typed and are looked up one by one (an unknown name is tried in lower case).
"""

from __future__ import annotations

import math
import operator
import re
from fractions import Fraction
from itertools import accumulate
from numbers import Number
from token import NUMBER
from typing import TYPE_CHECKING, Any

from .dimensions import DIMENSIONS

if TYPE_CHECKING:
    import pint

__all__ = ["UnreadableUnit", "angle_power", "dimension_words", "read_unit", "restate_message", "shown"]

# Nouns for dimensions a wrong unit may have that are not in DIMENSIONS.
_OTHER_NOUNS = {
    "meter ** 3": "a volume",
    "newton": "a force",
    "joule": "an energy",
    "watt": "a power",
    "coulomb": "an electric charge",
    "kilogram / meter ** 2": "a mass per area",
}

# Bounds on unit text. pint copies the term at every operator and builds its expression
# tree recursively, a level per operator: a product of 900 names takes it 0.2 s, and one
# of 2000 names is a RecursionError, so text longer than any unit is refused unread. The
# others are what a unit needs, beyond which text is a slip rather than a unit: a few
# levels of parentheses, exponents of a few digits, powers up to 12.
_LONGEST_UNIT = 200
_DEEPEST_NESTING = 8
_LONGEST_NUMBER = 6
_LARGEST_POWER = 12
_SHOWN_LENGTH = 60


def shown(value: object) -> str:
    """``repr(value)``, shortened so that a message stays one readable line."""
    if isinstance(value, str) and len(value) > _SHOWN_LENGTH:
        return repr(value[:_SHOWN_LENGTH]) + "..."
    text = repr(value)
    return text if len(text) <= _SHOWN_LENGTH + 2 else text[:_SHOWN_LENGTH] + "..."


_DEGREES = re.compile(r"(?:[°º˚]\s*|\bdeg(?:ree)?s?\s*)(c|f|k|celsius|fahrenheit|kelvin)\b", re.IGNORECASE)
_DEGREE_SIGN = re.compile(r"[°º˚]")  # left once temperatures are rewritten: an angle's, as in 30°
_SQUARE_OR_CUBIC = re.compile(
    r"\b(sq\.?|square|cu\.?|cubic)\s*"
    r"(ft|feet|foot|in|inch|inches|yd|yards?|mi|miles?|mm|cm|m|km|meters?|metres?)\b\.?",
    re.IGNORECASE,
)
_ABBREVIATION_DOT = re.compile(r"(?<=[^\W\d])\.(?=\s|$|[*/^)])")
_TO_PINT = str.maketrans("⋅×", "**")  # pint reads "·", and superscript digits and minus
# What is left once the spellings above are rewritten: names, numbers, spaces, the
# operators and the superscripts pint reads. Anything else is refused before pint sees
# it, because pint's tokenizer is Python's, which skips or rereads it: to pint,
# "ft # m" is ft, "ft, m" is ft*m, "ft;" is ft, "kg.m" is kg*m and a stray "°" is an angle.
_UNREADABLE_CHARACTER = re.compile(r"[^\w\s*/^().+\-·⁻]|(?<!\d)\.|\.(?!\d)")
# Python's number syntax, which the tokenizer follows, would also read "1e1" and "1_0" as 10.
_DECIMAL = re.compile(r"\d+(?:\.\d+)?")
_NAME_WITH_POWER = re.compile(r"([^\W\d_]+)([23])")


class UnreadableUnit(Exception):
    """The unit text does not parse; the argument is the reason, for a message."""


def _normalized(unit_text: str) -> str:
    """Rewrite the spellings people type that pint does not read into ones it does."""
    text = " ".join(unit_text.translate(_TO_PINT).split())
    text = _DEGREES.sub(lambda match: {"c": "degC", "f": "degF", "k": "K"}[match.group(1)[0].lower()], text)
    text = " ".join(_DEGREE_SIGN.sub(" degree ", text).split())
    text = _SQUARE_OR_CUBIC.sub(
        lambda match: f"{match.group(2)}**{3 if match.group(1)[0].lower() == 'c' else 2}", text
    )
    text = _ABBREVIATION_DOT.sub("", text)
    return "1" + text if text.startswith("/") else text  # "5/s" is 5 (1/s); pint has no unary "/"


def _nesting(text: str) -> int:
    return max(accumulate((character == "(") - (character == ")") for character in text), default=0)


def _token(token: Any) -> Any:
    """pint's reading of one token, refusing numbers no unit expression needs.

    A number in a unit is an exponent or the 1 of "1/s": a plain decimal, and short,
    since "ft^999999999" is a slip of the finger rather than a power.
    """
    from pint.util import ParserHelper

    if token.type == NUMBER and (len(token.string) > _LONGEST_NUMBER or not _DECIMAL.fullmatch(token.string)):
        raise ValueError(f"not an exponent: {token.string}")
    return ParserHelper.eval_token(token, non_int_type=Fraction)


def _power(base: Any, exponent: Any) -> Any:
    """pint's ``**``, for units only.

    pint raises numbers to powers exactly, so that "9**9**9" in a unit would compute an
    integer of 370 million digits (pint had not finished it after 20 s, and takes 3 s
    over "(3 ft)**9999999"). Here only a unit with no number in it is raised to a power,
    and only by a number: that multiplies its exponents, which costs nothing.
    """
    if isinstance(base, Number) or base.scale != 1 or not isinstance(exponent, Number):
        raise ValueError("only a unit is raised to a power, and only by a number")
    return base**exponent


# The operators of a unit expression: pint's evaluator with no "+", "-", "%" or "//"
# between terms (it raises for any operator not in the table), and the guarded power.
_OPERATORS = {"*": operator.mul, "": operator.mul, "/": operator.truediv, "**": _power}


def _unit_name(registry: pint.UnitRegistry, name: str) -> str:
    """The registry's own name for a unit name as typed, or raise :class:`UnreadableUnit`.

    The retry is in lower case, not pint's case-insensitive look-up: that one matches
    only names as defined, so it reads "FT" but not "KM", "KG" or "LBS" (prefixed units
    and plurals pint builds on demand).
    """
    for candidate in dict.fromkeys((name, name.lower())):
        try:
            return str(registry.get_name(candidate))
        except Exception:  # pint raises a family of errors for names it cannot read
            continue
    raise UnreadableUnit(f"unknown unit {shown(name)}")


def read_unit(registry: pint.UnitRegistry, unit_text: str, dimension: str) -> Any:
    """The pint unit of unit text as typed; offsets dropped for a difference.

    The text is read by pint's own preprocessors, tokenizer and expression tree, inside
    bounds on its length, characters, parentheses, numbers and powers (see
    :func:`_token` and :func:`_power`). This is ``UnitRegistry.parse_units`` taken
    apart: the names come out of the tree as typed and are looked up here one by one,
    which is what lets an unknown name be tried in lower case, "ft2" be read as ft**2,
    a message name the unit as typed, and "10 degC" be a difference where one is meant.
    """
    from pint import pint_eval
    from pint.util import ParserHelper, string_preprocessor

    unreadable = UnreadableUnit(f"cannot read the unit {shown(unit_text)}")
    if len(unit_text) > _LONGEST_UNIT:
        raise unreadable
    text = unit_text
    for preprocess in registry.preprocessors:  # pint's own: "%" is "percent"
        text = preprocess(text)
    text = _normalized(text)
    if _UNREADABLE_CHARACTER.search(text) or _nesting(text) > _DEEPEST_NESTING:
        raise unreadable
    try:
        term = pint_eval.build_eval_tree(pint_eval.tokenizer(string_preprocessor(text))).evaluate(
            _token, _OPERATORS
        )
    except Exception:  # pint raises a family of errors for text it cannot read
        raise unreadable from None
    if isinstance(term, (int, Fraction)):  # "1", or "1/1": pint reads numbers as Fraction here
        term = ParserHelper(term, non_int_type=Fraction)
    if term.scale != 1:  # "ft 2"
        raise unreadable
    resolved: dict[str, Fraction] = {}
    typed: dict[str, str] = {}
    for name, power in term.items():
        try:
            canonical = _unit_name(registry, name)
        except UnreadableUnit:
            match = _NAME_WITH_POWER.fullmatch(name)  # "ft2", "m3": one name to pint
            if match is None:
                raise
            canonical = _unit_name(registry, match.group(1))
            power = power * int(match.group(2))
        if not canonical:  # "dimensionless"
            continue
        if dimension == "temperature_difference" and f"delta_{canonical}" in registry:
            canonical = f"delta_{canonical}"  # "10 degC" is a difference of 10 K
        resolved[canonical] = resolved.get(canonical, Fraction(0)) + power
        typed.setdefault(canonical, name)
    for canonical, power in resolved.items():
        if abs(power) > _LARGEST_POWER:
            raise UnreadableUnit(f"the power of {shown(typed[canonical])} is too large")
    return registry.Unit(registry.UnitsContainer({name: power for name, power in resolved.items() if power}))


def angle_power(registry: pint.UnitRegistry, unit: Any) -> Fraction:
    """The power of the radian in ``unit``: 1 for an angle (deg, rad, turn) or a turn rate (deg/s,
    rpm), 0 for a plain number (%) or a frequency (Hz).

    pint counts the radian as dimensionless, so that ``30 deg`` is the plain number 0.5236 and
    ``1 Hz`` is 57.3 deg/s; its power is what tells an angle from a plain number.
    """
    power: Any = registry.get_root_units(unit)[1]._units.get("radian", 0)  # exact: a Fraction or an int
    return Fraction(power)


def dimension_words(registry: pint.UnitRegistry, unit: Any) -> str:
    """What a message says a wrong unit has: "the dimension of a length", "of an angle", ..."""
    dimensionality, angle = unit.dimensionality, angle_power(registry, unit)
    if not dimensionality and not angle:
        return "no dimension"
    for info in DIMENSIONS.values():
        if info.si_unit in _OTHER_NOUNS:
            continue
        target = registry.Unit(info.si_unit)
        if target.dimensionality == dimensionality and angle_power(registry, target) == angle:
            return f"the dimension of {info.noun}"
    if angle:  # deg^2, deg*m: the rest's words, with the angle
        power = "an angle" if angle == 1 else f"an angle^{angle}"
        if not dimensionality:
            return f"the dimension of {power}"
        return f"{dimension_words(registry, unit / registry.Unit('radian') ** angle)} times {power}"
    for other, noun in _OTHER_NOUNS.items():
        if registry.Unit(other).dimensionality == dimensionality:
            return f"the dimension of {noun}"
    parts = [
        name if power == 1 else f"{name}^{int(power) if float(power).is_integer() else float(power):g}"
        for name, power in dimensionality.items()
    ]
    return "the dimension " + "*".join(parts)


# ---------------------------------------------------------------------------------------
# Messages

#: SI unit labels in messages, and the dimension each is restated in (a kelvin is left as it
#: is: a temperature and a temperature difference print alike).
_MESSAGE_UNITS = {
    "m/s": "speed",
    "kg/m^3": "density",
    "kg/m^2": "wing_loading",
    "m^2": "area",
    "kg": "mass",
    "m": "length",
}
_MESSAGE_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?|[-+]?inf\b"
_MESSAGE_UNIT = "|".join(re.escape(unit) for unit in _MESSAGE_UNITS)
_MESSAGE_RANGE = re.compile(
    rf"(?P<open>[\[(])(?P<low>{_MESSAGE_NUMBER}), (?P<high>{_MESSAGE_NUMBER})(?P<close>[\])])"
    rf" (?P<unit>{_MESSAGE_UNIT})(?![\w^/])"
)
_MESSAGE_QUANTITY = re.compile(
    rf"(?<![\w.])(?P<number>{_MESSAGE_NUMBER}) (?P<unit>{_MESSAGE_UNIT})(?![\w^/])"
)
_MESSAGE_ASSIGNMENT = re.compile(rf"\b(?P<name>[a-z_]+)=(?P<number>{_MESSAGE_NUMBER})(?![\w.])")
_MESSAGE_PARAMETER = re.compile(
    rf"\b(?P<name>mean|sd|low|high|median|mode)(?P<equals> ?= ?)(?P<number>{_MESSAGE_NUMBER})(?![\w.])"
)
_MESSAGE_DISTRIBUTION = re.compile(r"^montecarlo\.(?P<name>[a-z_]+)\b")


def _restated_number(text: str, dimension: str, system: str) -> str:
    """The SI number ``text`` (as a message printed it) in ``system``'s unit, with no more digits
    than it takes to print back as ``text``: 1360.78 kg is 3000 lb, not 2999.99237."""
    from ..checks import shown_float
    from .units import _display_conversion, convert_si

    value = float(text)
    shown = float(convert_si(value, dimension, system))
    if not math.isfinite(shown):
        return f"{shown:g}"
    for digits in range(1, 11):
        candidate = float(f"{shown:.{digits}g}")
        back = float(_display_conversion(dimension, system).forward(candidate))
        if f"{back:g}" == f"{value:g}" and (back == value or f"{value:g}" == text):
            return f"{candidate:g}" if float(f"{candidate:g}") == candidate else f"{candidate:.{digits}g}"
    return shown_float(shown)


def restate_message(message: str, system: str) -> str:
    """An error message's SI quantities and valid ranges restated in ``system``'s units.

    The checks state what they refuse in SI (``mass = 1360.78 kg is outside the valid range (0,
    1000] kg``); after input in imperial units the same message reads ``mass = 3000 lb is outside
    the valid range (0, 2204.623] lb``. A sweep case's ``mass=1360.78`` gets its unit too, and so
    do the bare parameters (``mean=86.1826``) of a message about ``montecarlo.<field>``. Each
    number keeps the digits it needs to mean what the SI one said, and no float noise. Messages in
    SI (``system == "si"``) are returned as they are.
    """
    from ..spec import FIELDS
    from .units import _display_unit

    if system == "si":
        return message

    def unit_of(dimension: str) -> str:
        return _display_unit(dimension, system).label

    def in_range(match: re.Match[str]) -> str:
        dimension = _MESSAGE_UNITS[match["unit"]]
        low, high = (_restated_number(match[end], dimension, system) for end in ("low", "high"))
        return f"{match['open']}{low}, {high}{match['close']} {unit_of(dimension)}"

    def quantity(match: re.Match[str]) -> str:
        dimension = _MESSAGE_UNITS[match["unit"]]
        return f"{_restated_number(match['number'], dimension, system)} {unit_of(dimension)}"

    def assignment(match: re.Match[str]) -> str:
        spec_field = FIELDS.get(match["name"])
        if spec_field is None or spec_field.dimension not in _MESSAGE_UNITS.values():
            return match.group()
        dimension = str(spec_field.dimension)
        number = _restated_number(match["number"], dimension, system)
        return f"{match['name']}={number} {unit_of(dimension)}"

    text = _MESSAGE_RANGE.sub(in_range, message)
    text = _MESSAGE_QUANTITY.sub(quantity, text)
    text = _MESSAGE_ASSIGNMENT.sub(assignment, text)
    sampled = _MESSAGE_DISTRIBUTION.match(text)
    spec_field = FIELDS.get(sampled["name"]) if sampled else None
    if spec_field is not None and spec_field.dimension in _MESSAGE_UNITS.values():
        sampled_dimension = str(spec_field.dimension)

        def parameter(match: re.Match[str]) -> str:
            unit = unit_of(sampled_dimension)
            if match.string.startswith(f" {unit}", match.end()):
                return match.group()  # restated already
            number = _restated_number(match["number"], sampled_dimension, system)
            return f"{match['name']}{match['equals']}{number} {unit}"

        text = _MESSAGE_PARAMETER.sub(parameter, text)
    return text
