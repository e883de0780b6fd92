"""The seed's analysis redone on an arm: ``nutarm report``."""

from nutarm.report.terminal import terminal_report

__all__ = ["terminal_report"]
