"""parksim: game-theoretic parking search with limited lot information."""

__version__ = "0.1.0"
