"""An argparse parser for the project's command lines (no rclpy)."""

from __future__ import annotations

import argparse
import re


class Parser(argparse.ArgumentParser):
    """'-0.5mm' and '-1,0.3,1' are values, not options: argparse takes only bare
    negative numbers for values, and '--targets -1,0.3' then failed with
    "expected one argument"."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = re.compile(r'^-\.?\d')
