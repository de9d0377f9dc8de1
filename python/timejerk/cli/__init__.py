"""The `timejerk` command: one module per subcommand and their shared helpers."""

from timejerk.cli.main import main

__all__ = ["main"]
