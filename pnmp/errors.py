"""The one exception type that reaches users as a one-line message (exit code 2)."""


class PnmpError(Exception):
    """A problem with the user's input: a file, a key or a value. Printed as one line, never a traceback."""
