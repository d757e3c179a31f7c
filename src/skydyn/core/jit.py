"""How the core is compiled: numba's ``njit`` with the core's options, applied on first use.

Every function of the core is decorated with :func:`jit`, which only records it. numba is
imported, and the core's functions become numba dispatchers, when compiled code is first
called (:func:`compile_core`); until then, importing the core costs no numba start-up, and
the interpreted core (:mod:`skydyn.core.interpreted`) runs the same functions as Python. A
compiled function is compiled on its first call and cached on disk (``__pycache__`` beside
its module). With ``NUMBA_DISABLE_JIT=1`` (numba's own switch) or without numba, the
functions run as ordinary Python, for debugging and coverage.

The options: IEEE semantics (inf and NaN, never a Python exception, from
``error_model="numpy"``), no fast-math, so that every operation is rounded as
CPython rounds it and nothing is contracted into fused multiply-adds; the GIL
released (``nogil``), so threads run jumps on every core. ``inline=True``
marks the small functions of the hot path, which numba inlines where they are
called: a call would cost as much as their arithmetic.

Reference counting. Only the drivers (``allocates=True``) allocate arrays; every other
function of the core works in the workspace they hand it and keeps no array beyond the call,
so it is compiled without numba's reference counting (``_nrt=False``, a numba compiler flag).
With it, every array a function binds from the model tuple costs two atomic operations, and
the paper jump took 2.85 ms instead of 0.49 ms (summary mode, warm, on the 2-core development
machine; ``benchmarks/run.py`` measures it).
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

#: Whether the core can be compiled here (numba installed and not disabled).
COMPILED = importlib.util.find_spec("numba") is not None and os.environ.get("NUMBA_DISABLE_JIT", "0") in (
    "",
    "0",
)

_OPTIONS: dict[str, Any] = {"cache": True, "nogil": True, "error_model": "numpy"}
_LOCK = threading.Lock()
_DONE: list[bool] = []


class CoreFunction:
    """A core function as written, and its numba dispatcher once :func:`compile_core` has run.

    Calling it calls the compiled function (compiling the core first if need be).
    """

    def __init__(self, function: Callable[..., Any], options: dict[str, Any]) -> None:
        self.py_func = function
        self.options = options
        self.compiled: Any = None
        self.__name__ = function.__name__
        self.__qualname__ = function.__qualname__
        self.__module__ = function.__module__
        self.__doc__ = function.__doc__
        self.__wrapped__ = function

    def __call__(self, *args: Any) -> Any:
        if self.compiled is None:
            compile_core()
        if self.compiled is None:  # pragma: no cover - a core module imported after the rest
            import numba

            self.compiled = numba.njit(**self.options)(self.py_func)
        return self.compiled(*args)

    def __repr__(self) -> str:
        return f"<core function {self.__module__}.{self.__name__}>"


def jit(inline: bool = False, allocates: bool = False, **extra: Any) -> Callable[[Callable[..., Any]], Any]:
    """Decorator: a core function, compiled with the core's options (see the module's docstring)."""
    options = {**_OPTIONS, **extra}
    if inline:
        options["inline"] = "always"
    if not allocates:
        options["_nrt"] = False

    def record(function: Callable[..., Any]) -> CoreFunction:
        return CoreFunction(function, options)

    return record


def compile_core() -> None:
    """Make every core function a numba dispatcher, in every module of the core that names it.

    numba compiles a caller against the dispatchers its globals name, so all of them are put in
    place before anything is compiled. Without numba the functions stay plain Python.
    """
    if _DONE:
        return
    with _LOCK:
        if _DONE:
            return
        from . import drivers  # noqa: F401 - it imports every module of the core

        numba: Any
        try:
            import numba
        except ImportError:  # pragma: no cover - numba is a dependency; this keeps the core runnable
            numba = None
        if numba is not None and COMPILED:
            _refresh_cache(numba.__version__)
        modules = [m for name, m in list(sys.modules.items()) if name.startswith(__package__ + ".") and m]
        functions = {id(v): v for m in modules for v in vars(m).values() if isinstance(v, CoreFunction)}
        for function in functions.values():
            if function.compiled is None:
                options = {k: v for k, v in function.options.items() if numba is not None}
                function.compiled = numba.njit(**options)(function.py_func) if numba else function.py_func
        for module in modules:
            for name, value in list(vars(module).items()):
                if isinstance(value, CoreFunction):
                    setattr(module, name, value.compiled)
        _DONE.append(True)


#: The core's modules that only Python runs (packing, running, the interpreted core, the cells'
#: fit): an edit to them leaves the compiled cache valid, unless they come to hold a core function.
PYTHON_SIDE = frozenset({"__init__.py", "cells.py", "interpreted.py", "pack.py", "run.py"})

#: The file in the core's ``__pycache__`` that names the sources its compiled cache was built from.
_STAMP = "skydyn-core-sources.sha256"


def _refresh_cache(numba_version: str, folder: Path = Path(__file__).parent) -> None:
    """Drop numba's cached core when any of the core's sources changed since it was built.

    numba re-checks only the file of each cached function itself, so a cached caller keeps an
    old callee inlined from another module (or old column numbers from ``layout.py``) after an
    edit or an upgrade that leaves ``__pycache__`` behind. The whole core is keyed here by one
    hash of its sources and numba's version instead.
    """
    digest = hashlib.sha256(numba_version.encode())
    for source in sorted(folder.glob("*.py")):
        text = source.read_bytes()
        if source.name in PYTHON_SIDE and b"@jit(" not in text:
            continue
        digest.update(source.name.encode() + b"\0" + text)
    stamp = folder / "__pycache__" / _STAMP
    try:
        if stamp.read_text(encoding="ascii").strip() == digest.hexdigest():
            return
    except OSError:
        pass
    try:
        stamp.parent.mkdir(exist_ok=True)
        for cached in [*stamp.parent.glob("*.nbi"), *stamp.parent.glob("*.nbc")]:
            cached.unlink(missing_ok=True)
        stamp.write_text(digest.hexdigest() + "\n", encoding="ascii")
    except OSError:  # a read-only installation: numba then caches elsewhere, or not at all
        pass


def python_function(function: Any) -> Callable[..., Any]:
    """The plain Python function behind a core function (compiled or not)."""
    found: Callable[..., Any] = getattr(function, "py_func", function)
    return found
