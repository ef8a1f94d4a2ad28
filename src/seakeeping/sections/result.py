"""The common output of every 2D section solver (Lewis, close-fit conformal, Frank).

Modes are ``sway, heave, roll`` (index 0, 1, 2) in the project's axes (y to port, z up):
sway is positive to port, heave up, roll right-handed about x (starboard down), taken about
the origin on the centreplane at the calm waterline. A unit roll moves a contour point
``(y, z)`` by ``(-z, y)``, so the roll normal is ``n_roll = y n_z - z n_y``.

All coefficients are per unit length of the (full, two-sided) section, in SI units:
``a_jk`` [kg/m, kg, kg m], ``b_jk`` [kg/(m s), kg/s, kg m/s]. The radiation force in mode j due
to a motion ``Re{x_k exp(i w t)}`` is ``F_j = -(-w^2 a_jk + i w b_jk) x_k``.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np


@dataclass(frozen=True)
class SectionCoefficients:
    """Batched 2D hydrodynamic coefficients of ``n_sec`` sections at ``n_omega`` frequencies.

    Attributes
    ----------
    omega : (n_omega,) radian frequencies [rad/s].
    added_mass, damping : (n_sec, n_omega, 3, 3) real, modes (sway, heave, roll).
    wave_amplitude : (n_sec, n_omega, 3) complex. Far-field radiated wave amplitude per unit
        motion amplitude (m/m for sway and heave, m/rad for roll), on the side y > 0, with the
        phase relative to the motion; the energy relation is
        ``b_jk = rho g^2 Re(A_j conj(A_k)) / w^3`` for modes of the same symmetry (sway and
        roll, or heave alone; heave does not couple with sway and roll).
    added_mass_zero, added_mass_infinite : (n_sec, 3, 3) limits for w -> 0 and w -> inf
        (entries that are infinite in 2D, e.g. heave at w -> 0, are ``inf``).
    panel_y, panel_z : (n_sec, n_panels) control points on the wetted contour (waterline axes),
        or None for solvers that do not give potentials.
    potential : (n_sec, n_omega, 3, n_panels) complex radiation potential per unit motion
        velocity amplitude at the control points, or None.
    method : name of the solver.
    """

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    wave_amplitude: np.ndarray
    added_mass_zero: np.ndarray
    added_mass_infinite: np.ndarray
    method: str
    panel_y: np.ndarray | None = None
    panel_z: np.ndarray | None = None
    potential: np.ndarray | None = None


def placed(parts: list[SectionCoefficients], masks: list[np.ndarray]) -> SectionCoefficients:
    """Results of batches of sections put together: the sections of ``parts[i]`` where
    ``masks[i]`` (boolean, all of one length) is true, zeros where no mask is."""
    first = parts[0]
    joined = {}
    for f in fields(first):
        values = [getattr(part, f.name) for part in parts]
        if isinstance(values[0], np.ndarray) and f.name != "omega":
            out = np.zeros((masks[0].size, *values[0].shape[1:]),
                           dtype=np.result_type(*values))
            for mask, value in zip(masks, values, strict=True):
                out[mask] = value
            joined[f.name] = out
    return replace(first, **joined)
