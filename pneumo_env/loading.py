"""The one strict loader: a (nested) dataclass from a mapping, and mappings from YAML files.

:func:`from_mapping` builds a dataclass from a mapping the way every config of the package
is built (plant parameters, randomisation, controller configs, fit options, training and
residual configs):

* an unknown key is an error that lists the valid fields;
* every value is checked against the field's type hint with :mod:`pneumo_env.validation`
  (``float``, ``int``, ``bool``, ``str``, ``X | None``, ``tuple[...]``, ``list[...]``,
  ``dict[...]``, nested dataclasses) and converted to the plain type (a YAML list becomes a
  tuple, ``np.int64`` an ``int``);
* a nested dataclass field takes a (possibly partial) mapping, applied on top of ``base``'s
  value of that field;
* the dataclass's own ``__post_init__`` then checks ranges and cross-field rules.

:func:`read_mapping` reads a YAML file into a mapping, with one-line errors that name the
file: missing, a directory, binary, not UTF-8, invalid YAML, empty (an empty file or
``/dev/null`` is an error, not "all defaults") or not a mapping. A UTF-8 byte-order mark
(as Excel writes it) is accepted.
"""

from __future__ import annotations

import dataclasses
import functools
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

from pneumo_env import validation as V
from pneumo_env.errors import UserError
from pneumo_env.files import read_text

T = TypeVar("T")

__all__ = ["from_mapping", "read_mapping"]


@functools.cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _coerce(owner: str, name: str, value: Any, hint: Any, base: Any = None) -> Any:
    """``value`` checked against the type hint ``hint`` and converted to its plain type."""
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if hint is Any or hint is object:
        return value
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        options = [a for a in args if a is not type(None)]
        errors = []
        for option in options:
            try:
                return _coerce(owner, name, value, option, base)
            except UserError as exc:
                errors.append(exc)
        if len(errors) == 1:
            raise errors[0]
        raise UserError(
            f"{owner}.{name}={value!r} must be one of the types "
            f"{[getattr(a, '__name__', str(a)) for a in args]}, got {V.describe(value)}"
        )
    if dataclasses.is_dataclass(hint) and isinstance(hint, type):
        if isinstance(value, hint):
            return value
        if not isinstance(value, Mapping):
            raise UserError(
                f"{owner}.{name} must be a mapping of {hint.__name__} fields, got "
                f"{V.describe(value)}"
            )
        return from_mapping(hint, value, base=base, owner=f"{owner}.{name}")
    if hint is bool:
        return V.check_bool(owner, name, value)
    if hint is int:
        return V.check_int(owner, name, value)
    if hint is float:
        return V.check_float(owner, name, value)
    if hint is str:
        return V.check_str(owner, name, value)
    if origin is tuple or origin is list:
        if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, (list, tuple)):
            raise UserError(f"{owner}.{name}={value!r} must be a list, got {V.describe(value)}")
        if origin is tuple and args and not (len(args) == 2 and args[1] is Ellipsis):
            if len(value) != len(args):
                raise UserError(
                    f"{owner}.{name}={value!r} must have {len(args)} entries, got {len(value)}"
                )
            items = [
                _coerce(owner, f"{name}[{i}]", v, a)
                for i, (v, a) in enumerate(zip(value, args, strict=True))
            ]
        else:
            item = args[0] if args else Any
            items = [_coerce(owner, f"{name}[{i}]", v, item) for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict or hint is dict:
        return V.check_mapping(owner, name, value)
    return value  # a type the loader does not know: left to __post_init__


def from_mapping(cls: type[T], data: Any, *, base: T | None = None, owner: str | None = None) -> T:
    """Build dataclass ``cls`` from ``data``; fields missing from ``data`` keep ``base``'s
    values (or the defaults).

    Args:
        cls: a dataclass.
        data: a mapping of field names to values (e.g. parsed YAML).
        base: an instance whose values the mapping changes (nested mappings are applied on
            top of ``base``'s nested values); None: the class defaults.
        owner: name used in error messages (default ``cls.__name__``).

    Returns:
        The new, validated instance.

    Raises:
        UserError: ``data`` is not a mapping, a key is not a field (the message lists the
            valid ones), or a value has the wrong type or range.
    """
    owner = owner or cls.__name__
    if not isinstance(data, Mapping):
        raise UserError(
            f"{owner} must be a mapping of {cls.__name__} fields, got {V.describe(data)}"
        )
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    for key in data:
        if key not in fields:
            raise UserError(f"{owner} has no field {key!r}; valid fields: {sorted(fields)}")
    hints = _hints(cls)
    changes = {
        key: _coerce(
            owner,
            key,
            value,
            hints.get(key, Any),
            getattr(base, key) if base is not None else None,
        )
        for key, value in data.items()
    }
    if base is not None:
        return dataclasses.replace(base, **changes)
    return cls(**changes)


def read_mapping(path: str | Path, what: str, section: str | None = None) -> dict[str, Any]:
    """The mapping in YAML file ``path`` (under top-level key ``section`` if it has one).

    Args:
        path: the YAML file.
        what: what the file should hold, for messages (``"PlantParams"``).
        section: optional top-level key: if the document is a mapping with this key and its
            value is a mapping, that value is returned (``plant:`` in a params file).

    Raises:
        UserError: the file is missing, unreadable, binary, not valid YAML, empty or not a
            mapping; the message names the file.
    """
    import yaml

    text = read_text(path, what=f"YAML file of {what}")
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise UserError(f"{path}: not valid YAML{where}: {problem}") from None
    if data is None:
        raise UserError(f"{path}: the file is empty; expected a mapping of {what} fields")
    if not isinstance(data, Mapping):
        raise UserError(
            f"{path}: expected a mapping of {what} fields, got a YAML {type(data).__name__}"
        )
    if section is not None and isinstance(data.get(section), Mapping):
        data = data[section]
    return dict(data)
