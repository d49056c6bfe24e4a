"""Calibration and validation of the plant against bench logs (thesis chapters 3-4).

Modules: :mod:`.logs` (CSV format, loader, writer), :mod:`.generator` (synthetic bench
logs), :mod:`.parameters` (fit parameters by name), :mod:`.simulation` (numba log driver),
:mod:`.fit` (least squares (3.1)), :mod:`.validation` ((4.1), (4.2), Figure 4.1),
:mod:`.report`, :mod:`.cli` (``calibrate``, ``make-logs``). See ``docs/calibration.md``.
"""
