"""A record of open-loop samples (no rclpy): what the rig's sensors gave for a command sequence."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Recording:
    """Samples of an open-loop run, SI units."""

    rate: float
    u: np.ndarray  # commanded valve voltage [V]
    x: np.ndarray  # encoder position [m] (quantised)
    p1: np.ndarray  # pressure sensor 1 [Pa abs]
    p2: np.ndarray  # pressure sensor 2 [Pa abs]
    x_true: np.ndarray  # simulator truth [m]; on a rig, the encoder position again

    @property
    def t(self) -> np.ndarray:
        return np.arange(self.u.size) / self.rate

    @property
    def dp(self) -> np.ndarray:
        return self.p1 - self.p2
