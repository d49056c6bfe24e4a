"""The one exception class for input a user can fix.

:class:`UserError` marks a bad value, option or file: something the person running the code
can correct, as opposed to a bug. It subclasses ``ValueError``, so every caller that catches
``ValueError`` (and every test that expects one) keeps working; the command-line entry points
(:func:`pneumo_env.cliutil.cli_main`) print it as one line on stderr and exit with code 2,
while any other exception keeps its traceback (a traceback is for bugs only).
"""

from __future__ import annotations


class UserError(ValueError):
    """Input the user can fix; the message names the field, file or option, the value and
    what is allowed."""
