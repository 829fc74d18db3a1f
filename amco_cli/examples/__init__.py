"""Examples that ship with AMCO: ``point_backend`` is a complete third-party backend (docs/backends.md)."""
