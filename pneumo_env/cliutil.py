"""What every command line of the package shares: one-line user errors, exit code 2.

A user error (a bad option, a missing, unreadable or corrupt file, a value out of range) is
answered with **one line on stderr** naming the problem, ``<prog>: error: <message>``, and
**exit code 2**; a traceback is for bugs only. The pieces:

* :class:`ArgumentParser`: argparse whose errors are that one line (no usage block);
* argparse ``type=`` functions that reject bad numbers while parsing:
  :func:`positive_int`, :func:`non_negative_int`, :func:`int_at_least`,
  :func:`finite_float`, :func:`float_in`, :func:`duration_s`;
* :func:`cli_main`: decorator of a ``main(argv) -> int`` that turns a
  :class:`~pneumo_env.errors.UserError` or an ``OSError`` (missing file, full disk,
  permission denied) into that line and code 2, and always returns an int (also for
  ``--help`` and argparse errors, so tests can call ``main([...])``);
* :func:`user_input`: a context that marks a block as consuming user input, so that a
  ``ValueError`` raised in it (e.g. an unknown controller name) becomes a ``UserError``.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import math
import sys
from collections.abc import Callable, Iterator

from pneumo_env.errors import UserError

EXIT_OK = 0
EXIT_USER_ERROR = 2
"""Exit code of every user error (argparse's own convention)."""
MAX_EPISODE_DURATION_S = 86_400.0
"""Longest simulated episode a command line accepts [s]: 24 h = 4.32 M PWM periods, whose
trajectory (a few float64 per period) takes a few hundred MB. ``--duration 1e9`` would ask
for hundreds of GiB."""

__all__ = [
    "EXIT_USER_ERROR",
    "MAX_EPISODE_DURATION_S",
    "ArgumentParser",
    "cli_main",
    "duration_s",
    "finite_float",
    "float_in",
    "int_at_least",
    "non_negative_int",
    "positive_int",
    "user_input",
]


def one_line(message: object) -> str:
    """``message`` with all whitespace runs (newlines included) collapsed to one space."""
    return " ".join(str(message).split())


class ArgumentParser(argparse.ArgumentParser):
    """``argparse.ArgumentParser`` whose usage errors are one line on stderr, exit code 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {one_line(message)} (see --help)\n")


def _parse_int(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None


def int_at_least(lo: int) -> Callable[[str], int]:
    """argparse type: an integer >= ``lo``."""

    def parse(text: str) -> int:
        v = _parse_int(text)
        if v < lo:
            raise argparse.ArgumentTypeError(f"{text!r} must be an integer >= {lo}")
        return v

    parse.__name__ = f"integer >= {lo}"
    return parse


positive_int = int_at_least(1)
"""argparse type: an integer >= 1."""
non_negative_int = int_at_least(0)
"""argparse type: an integer >= 0 (seeds)."""


def _parse_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"{text!r} must be a finite number")
    return v


def finite_float(text: str) -> float:
    """argparse type: a finite float (no nan, no inf)."""
    return _parse_float(text)


def float_in(
    lo: float, hi: float, lo_open: bool = False, hi_open: bool = False
) -> Callable[[str], float]:
    """argparse type: a finite float in ``[lo, hi]`` (``lo_open``/``hi_open``: exclude)."""
    interval = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"

    def parse(text: str) -> float:
        v = _parse_float(text)
        if (v <= lo if lo_open else v < lo) or (v >= hi if hi_open else v > hi):
            raise argparse.ArgumentTypeError(f"{text!r} is outside the allowed range {interval}")
        return v

    parse.__name__ = f"number in {interval}"
    return parse


MIN_EPISODE_DURATION_S = 0.02
"""Shortest simulated episode a command line accepts [s]: one PWM period at 50 Hz."""
duration_s = float_in(MIN_EPISODE_DURATION_S, MAX_EPISODE_DURATION_S)
"""argparse type: a simulated duration in [0.02, 86400] s (:data:`MIN_EPISODE_DURATION_S`,
:data:`MAX_EPISODE_DURATION_S`); 0, negative, nan and inf are rejected."""


@contextlib.contextmanager
def user_input(what: str = "", also: tuple[type[BaseException], ...] = ()) -> Iterator[None]:
    """Treat a ``ValueError``/``KeyError``/``TypeError`` (and ``also``) raised in the block
    as a user error.

    Use it around the code that turns options and files into objects (before the long work
    starts), where such an error can only come from the input.

    Args:
        what: prefix of the message (e.g. ``"--policies pid"``).
        also: further exception types to treat so (e.g. ``zipfile.BadZipFile`` while loading
            a model file).
    """
    try:
        yield
    except UserError:
        raise
    except (ValueError, KeyError, TypeError, *also) as exc:
        prefix = f"{what}: " if what else ""
        kind = "" if type(exc) is ValueError else f"{type(exc).__name__}: "
        raise UserError(f"{prefix}{kind}{one_line(exc)}") from exc


def corrupt_file_errors() -> tuple[type[BaseException], ...]:
    """What reading a corrupt YAML, zip or pickle file raises (for :func:`user_input`)."""
    import pickle
    import zipfile

    import yaml

    return (yaml.YAMLError, zipfile.BadZipFile, EOFError, pickle.UnpicklingError)


def cli_main(prog: str) -> Callable[[Callable[..., int]], Callable[..., int]]:
    """Decorate a ``main(argv=None) -> int``: user errors become one stderr line and code 2.

    Args:
        prog: the command's name in messages (``"pneumo-env calibrate"``).
    """

    def decorate(main: Callable[..., int]) -> Callable[..., int]:
        @functools.wraps(main)
        def wrapper(*args, **kwargs) -> int:
            try:
                return int(main(*args, **kwargs) or 0)
            except SystemExit as exc:  # argparse: --help (0) or a usage error (2)
                code = exc.code
                if code is None or isinstance(code, int):
                    return code or 0
                print(f"{prog}: error: {one_line(code)}", file=sys.stderr)
                return EXIT_USER_ERROR
            except UserError as exc:
                print(f"{prog}: error: {one_line(exc)}", file=sys.stderr)
                return EXIT_USER_ERROR
            except OSError as exc:
                name = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
                reason = exc.strerror or one_line(exc)
                print(f"{prog}: error: {name}{reason}", file=sys.stderr)
                return EXIT_USER_ERROR
            except KeyboardInterrupt:
                print(f"{prog}: interrupted", file=sys.stderr)
                return 130

        return wrapper

    return decorate
