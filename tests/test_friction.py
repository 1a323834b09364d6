"""The guide's friction models (pam_sim.model): the switch of Fig. 3 and LuGre.

LuGre is characterised as friction models are on a test bench: the contact
driven through a prescribed motion, the force read (pre-sliding hysteresis,
breakaway, the Stribeck curve at steady sliding, the energy a cycle
dissipates), then the whole plant under a force below breakaway."""

import math

import numpy as np
import pytest

from pam_sim import model
from pam_sim.params import ParameterError, PlantParams
from pam_sim.plant import Plant

LUGRE = PlantParams.default().replace(friction_model=1.0)
P = LUGRE.vector()
FS, FC, VS = LUGRE.static_friction, LUGRE.coulomb_friction, LUGRE.stribeck_velocity
SIGMA_0 = LUGRE.bristle_stiffness


def driven(x_of_t, t_end, dt=1e-6):
    """The contact driven through x(t): (t, x, friction force) every step (the
    bristle integrated with Heun at dt; the element only, no plant)."""
    n = int(round(t_end / dt))
    t = np.arange(n + 1) * dt
    x = x_of_t(t)
    v = np.gradient(x, dt)
    z, force = 0.0, np.zeros(n + 1)
    for k in range(n + 1):
        force[k], dz = model.lugre_friction(P, v[k], z)
        if k < n:
            _, dz_b = model.lugre_friction(P, v[k + 1], z + dt * dz)
            z += 0.5 * dt * (dz + dz_b)
    return t, x, force


def test_below_breakaway_the_guide_deflects_with_a_hysteresis_loop_not_a_slip():
    """0.5 um back and forth at 2 Hz: the force follows the deflection elastically
    (slope near sigma_0), stays below static friction, and encloses a loop."""
    amp, w = 0.5e-6, 2 * math.pi * 2.0
    t, x, f = driven(lambda t: amp * np.sin(w * t), 1.0)
    last = t >= 0.5  # the second cycle
    assert np.abs(f[last]).max() < FS
    slope = np.polyfit(x[last], f[last], 1)[0]
    assert 0.5 * SIGMA_0 < slope <= 1.01 * SIGMA_0
    work = np.trapezoid(f[last], x[last])  # around one closed cycle
    assert work > 0.0  # a loop, and it dissipates


def test_breakaway_comes_at_the_static_level_then_the_guide_slides():
    """A slow ramp of position (a hundredth of the Stribeck velocity, 30 um): the
    force rises elastically to static friction within a few pre-sliding
    distances (FS / sigma_0, 2 um), then the contact slides at g(v) = FS."""
    v = 0.01 * VS
    t, x, f = driven(lambda t: v * t, 30e-6 / v, dt=1e-3)
    assert f.max() == pytest.approx(FS, rel=0.005)
    assert x[np.argmax(f > 0.95 * FS)] < 4.0 * FS / SIGMA_0
    assert f[-1] == pytest.approx(FC + (FS - FC) * math.exp(-1e-4), rel=1e-3)


@pytest.mark.parametrize('ratio', [0.5, 1.0, 3.0])
def test_steady_sliding_follows_the_stribeck_curve(ratio):
    v = ratio * VS
    _, _, f = driven(lambda t: v * t, 40e-6 / v, dt=2e-5)  # 20 pre-sliding distances
    assert f[-1] == pytest.approx(FC + (FS - FC) * math.exp(-(ratio**2)), rel=1e-4)


@pytest.mark.parametrize('amplitude', [0.2e-6, 1e-6, 5e-6, 50e-6])
def test_a_cycle_never_gives_energy_back(amplitude):
    """From pre-sliding to gross sliding, the work of friction around a cycle of
    the motion is not negative (the model is dissipative at these parameters)."""
    w = 2 * math.pi * 1.0
    t, x, f = driven(lambda t: amplitude * np.sin(w * t), 2.0, dt=2e-6)
    last = t >= 1.0
    assert np.trapezoid(f[last], x[last]) >= 0.0


def test_the_plant_under_a_force_below_breakaway_stays_within_pre_sliding():
    """The whole plant (valve centred, no noise), a 2 N push and pull on the mover
    (static friction 3.2 N): with LuGre it deflects by a few hundred nm and comes
    back; the switch model holds it rigidly. Neither slips away."""
    quiet = dict(command_noise=0.0, supply_ripple=0.0, pressure_noise=0.0)
    moves = {}
    for name, params in (
        ('lugre', LUGRE.replace(**quiet)),
        ('switch', PlantParams.default().replace(**quiet)),
    ):
        plant = Plant(params, 1e-3, seed=1, position=0.0)
        for _ in range(500):
            plant.step(0.0)  # settle at the centred valve
        x0, path = plant.position, []
        for force in (2.0, -2.0, 2.0, 0.0):
            plant.set_external_force(force)
            for _ in range(300):
                plant.step(0.0)
                path.append(plant.position - x0)
        moves[name] = np.array(path)
    lugre, switch = moves['lugre'], moves['switch']
    assert np.abs(switch).max() == 0.0  # rigidly held: the switch has no pre-sliding
    assert 20e-9 < np.abs(lugre).max() < FS / SIGMA_0  # elastic, below the pre-sliding distance
    assert lugre[299] > 0 > lugre[599]  # it follows the push and the pull


def test_a_friction_model_other_than_0_or_1_is_refused():
    with pytest.raises(ParameterError, match='friction_model'):
        PlantParams.default().replace(friction_model=0.5)
