"""The one base class of input errors.

Every error that means "the input cannot be used" (a scenario, a state, a results file, a
strategy name, a request too large to serve) derives from :class:`InputError`, so the command
line catches one class and answers with one line and exit code 2. Lower layers raise it without
knowing about the command line.
"""

from __future__ import annotations


class InputError(ValueError):
    """Input that parksim cannot use; the message names the input and what was expected."""


class BadInput(InputError):
    """A command-line argument that cannot be used (raised by the commands themselves)."""
