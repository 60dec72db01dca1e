"""The specimen tool's error, at the bottom of the package's imports (it imports nothing
of woodspec), so that every stage can raise it without importing the pipeline."""


class SpecimenError(ValueError):
    """Invalid specimen parameters (reported by the CLI as a one-line error)."""
