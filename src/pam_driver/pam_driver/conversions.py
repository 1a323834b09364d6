"""Unit conversions between the I/O board and SI (no rclpy).

- encoder: counts -> m (resolution, sign, zero offset);
- pressure sensors: ADC counts -> sensor volts -> Pa absolute (per sensor
  gain and offset; e.g. a 1-5 V transmitter for 0..1 MPa);
- valve DAC: command volts relative to the valve centre -> DAC counts
  (centre, scale, limits); NaN, inf and absurd values never reach the DAC.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Encoder:
    resolution: float = 1.0e-7  # [m/count]
    sign: int = 1  # +1 or -1: which way counts up
    zero_offset: int = 0  # [counts] reading at x = 0

    def __post_init__(self):
        if not (self.resolution > 0 and math.isfinite(self.resolution)):
            raise ValueError(f'encoder resolution {self.resolution!r} m must be positive')
        if self.sign not in (1, -1):
            raise ValueError(f'encoder sign {self.sign!r} must be +1 or -1')

    def counts(self, raw: int) -> int:
        """Counts relative to the zero, in the +x direction."""
        return self.sign * (int(raw) - self.zero_offset)

    def position(self, raw: int) -> float:
        return self.counts(raw) * self.resolution

    def raw(self, position: float) -> int:
        """The board's reading at a position (used by the emulator)."""
        return int(round(position / self.resolution)) * self.sign + self.zero_offset


@dataclass(frozen=True)
class PressureSensor:
    gain: float = 2.5e5  # [Pa/V] (1-5 V for 0..1 MPa absolute)
    offset: float = -2.5e5  # [Pa] at 0 V
    adc_bits: int = 12
    adc_reference: float = 5.0  # [V] full scale

    def __post_init__(self):
        if not (self.gain > 0 and math.isfinite(self.gain) and math.isfinite(self.offset)):
            raise ValueError(
                f'pressure sensor gain {self.gain!r} Pa/V must be positive and '
                f'offset {self.offset!r} Pa finite'
            )
        if not 8 <= self.adc_bits <= 16 or not self.adc_reference > 0:
            raise ValueError('adc_bits must be 8..16 and adc_reference positive')

    @property
    def full_scale(self) -> int:
        return (1 << self.adc_bits) - 1

    def volts(self, adc: int) -> float:
        return adc * self.adc_reference / self.full_scale

    def pascal(self, adc: int) -> float:
        return self.offset + self.gain * self.volts(adc)

    def adc(self, pressure: float) -> int:
        """The ADC reading for a pressure, clamped to the ADC's range (emulator)."""
        v = (pressure - self.offset) / self.gain
        return max(0, min(self.full_scale, int(round(v / self.adc_reference * self.full_scale))))

    @property
    def resolution(self) -> float:
        """[Pa] per ADC count."""
        return self.gain * self.adc_reference / self.full_scale


@dataclass(frozen=True)
class ValveDac:
    centre: float = 5.0  # [V] absolute: the valve's centre (MPYE: 0-10 V, centre 5 V)
    dac_bits: int = 16
    dac_reference: float = 10.0  # [V] full scale
    limit: float = 2.0  # [V] relative to the centre: the configured command limit

    def __post_init__(self):
        if not 0 < self.centre < self.dac_reference:
            raise ValueError(f'valve centre {self.centre} V must lie inside the DAC range')
        if not 0 < self.limit <= min(self.centre, self.dac_reference - self.centre):
            raise ValueError(f'valve limit {self.limit} V must be positive and fit the DAC range')

    @property
    def full_scale(self) -> int:
        return (1 << self.dac_bits) - 1

    def clamp(self, volts: float) -> tuple[float, bool]:
        """(safe command [V] relative to the centre, whether it was changed).

        NaN -> the centre; +/-inf and values beyond the limit -> the limit."""
        if math.isnan(volts):
            return 0.0, True
        if volts > self.limit:
            return self.limit, True
        if volts < -self.limit:
            return -self.limit, True
        return float(volts), False

    def counts(self, volts: float) -> int:
        """DAC counts for a command relative to the centre (clamped first)."""
        v, _ = self.clamp(volts)
        return int(round((self.centre + v) / self.dac_reference * self.full_scale))

    def volts(self, counts: int) -> float:
        """Command relative to the centre for DAC counts (emulator)."""
        return counts * self.dac_reference / self.full_scale - self.centre
