"""The step info dict, with a deep copy as cheap as its contents allow.

SB3's ``DummyVecEnv`` deep-copies every step's info. The env's info is a dict of flat dicts
of Python scalars (plus ``time_s``), for which a deep copy is one ``dict.copy()`` per
sub-dict; :func:`copy.deepcopy`'s generic recursion over ~35 entries cost ~80-140 µs a step,
as much as the plant. Anything else a wrapper adds (an array, a nested dict) is deep-copied
the generic way.
"""

from __future__ import annotations

import copy
from typing import Any

_ATOMIC = frozenset((int, float, bool, str, type(None)))


class StepInfo(dict):
    """A ``dict`` whose ``copy.deepcopy`` copies flat scalar sub-dicts with ``dict.copy``."""

    __slots__ = ()

    def __deepcopy__(self, memo: dict[int, Any]) -> StepInfo:
        out = StepInfo()
        memo[id(self)] = out
        for key, value in self.items():
            kind = type(value)
            if kind in _ATOMIC:
                out[key] = value
            elif kind is dict and _ATOMIC.issuperset(map(type, value.values())):
                out[key] = value.copy()  # a flat dict of immutable scalars
            else:
                out[key] = copy.deepcopy(value, memo)
        return out

    def __reduce__(self) -> tuple:
        return (StepInfo, (dict(self),))
