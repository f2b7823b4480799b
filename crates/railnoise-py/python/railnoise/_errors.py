"""The exceptions railnoise raises (the native module raises these same classes)."""

from typing import Optional


class ScenarioError(ValueError):
    """A scenario or argument the user can fix (the command line's exit code 1).

    The message is the command line's. Where known: ``key`` is the scenario key or argument at
    fault (``"speed_kmh"``, ``"foo"``), ``value`` the value given (in the key's unit),
    ``allowed`` what is allowed, and ``file`` the scenario file; each is None otherwise.
    """

    key: Optional[str] = None
    value: Optional[float] = None
    allowed: Optional[str] = None
    file: Optional[str] = None

    def __init__(self, message: str, key: Optional[str] = None, value: Optional[float] = None,
                 allowed: Optional[str] = None, file: Optional[str] = None):
        super().__init__(message)
        self.key, self.value, self.allowed, self.file = key, value, allowed, file

    def __reduce__(self):
        # Whole across processes (a Dask worker's error, raised on the client).
        return (type(self), (str(self), self.key, self.value, self.allowed, self.file))


class ComputationError(RuntimeError):
    """A failure the user cannot fix, such as a solver that did not converge or an
    integration that diverged (the command line's exit code 2)."""
