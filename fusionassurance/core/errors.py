"""One error type for bad user input, so the CLI can print one clear line."""

from __future__ import annotations


class ConfigError(ValueError):
    """Bad input: names the file and the field that is wrong.

    Raised before any simulation starts (malformed route file, unknown agent,
    missing network, ...). ``str(err)`` is the whole message a user sees.
    """

    def __init__(self, source: str, field: str | None, message: str):
        self.source = str(source)
        self.field = field
        self.message = message
        where = f"{self.source}: field '{field}'" if field else self.source
        super().__init__(f"{where}: {message}")

    def __reduce__(self):  # picklable (a collection's child process hands it to its parent)
        return (type(self), (self.source, self.field, self.message))


class CheckpointError(RuntimeError):
    """A checkpoint that cannot be used; the message names the file."""

    def __init__(self, path: str, message: str):
        self.path = str(path)
        self.message = message
        super().__init__(f"{path}: {message}")

    def __reduce__(self):
        return (type(self), (self.path, self.message))
