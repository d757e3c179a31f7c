"""Checks of parameter values, with messages that name the field, value, range and unit."""

from __future__ import annotations

import math


class ParameterError(ValueError):
    """A parameter is outside its valid range. The message is one line for a user."""


def check_range(
    field: str,
    value: object,
    low: float,
    high: float,
    unit: str,
    *,
    low_open: bool = False,
    high_open: bool = False,
) -> float:
    """Return ``value`` as a float if it is finite and within the range, else raise.

    Parameters
    ----------
    field : str
        The name the user knows the parameter by.
    value : object
        The value to check.
    low, high : float
        The bounds of the valid range (``math.inf`` for none).
    unit : str
        The unit of the value and of the bounds, as printed.
    low_open, high_open : bool
        Whether the bounds themselves are excluded.
    """
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        span = _span(low, high, unit, low_open, high_open)
        raise ParameterError(f"{field} = {value!r} is not a number; valid range {span}") from None
    below = number <= low if low_open else number < low
    above = number >= high if high_open else number > high
    if math.isnan(number) or math.isinf(number) or below or above:
        span = _span(low, high, unit, low_open, high_open)
        raise ParameterError(
            f"{field} = {number:g} {unit} is outside the valid range {span}".replace("  ", " ")
        )
    return number


def _span(low: float, high: float, unit: str, low_open: bool, high_open: bool) -> str:
    """A valid range as a message prints it: ``[0, 5] m``, ``(0, inf) kg``."""
    left = "(" if low_open else "["
    right = ")" if high_open else "]"
    return f"{left}{shown_float(low)}, {shown_float(high)}{right} {unit}".rstrip()


def shown_float(value: float, digits: int = 10) -> str:
    """A number for a message without float noise: ``:g`` where that is the number itself, else at
    most ``digits`` significant digits (``4.535923700000001`` is ``"4.5359237"``, ``1e9`` ``"1e+09"``).
    """
    short = f"{value:g}"
    if not math.isfinite(value) or float(short) == value:
        return short
    return f"{value:.{digits}g}"


#: The largest magnitude a float holds (about 1.8e308).
LARGEST_FLOAT = 1.7976931348623157e308


def shown_number(value: object) -> str:
    """A number for a message: an integer too long to read by its digit count, else its repr."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10**20:
        sign = "-" if value < 0 else ""
        try:
            digits = str(len(str(abs(value))))
        except ValueError:  # beyond Python's limit on converting integers to text
            digits = f"{int(abs(value).bit_length() * 0.30103)}+"
        return f"a {sign}{digits}-digit number"
    if isinstance(value, str) and len(value.strip()) > 20 and value.strip().lstrip("+-").isdigit():
        return shown_number(int(value.strip()[:4000]) * 10 ** max(0, len(value.strip()) - 4000))
    text = repr(value)
    return text if len(text) <= 62 else text[:60] + "..."


def as_float(where: str, value: object, valid: str = "") -> float:
    """``float(value)``, or a one-line :class:`ParameterError` for an integer beyond any float.

    ``valid`` describes the valid range (``"the valid range (0, 1000] kg"``) when it is known.
    """
    try:
        return float(value)  # type: ignore[arg-type]
    except OverflowError:
        if valid:
            raise ParameterError(f"{where} = {shown_number(value)} is outside {valid}") from None
        raise ParameterError(
            f"{where} = {shown_number(value)} is beyond the largest number a float holds "
            f"({LARGEST_FLOAT:.3g})"
        ) from None
