"""Global added mass and damping by strip integration: STF (1970) and the Ordinary Strip Method.

Sectional coefficients ``a, b`` have shape ``(n_x, *C, 3, 3)`` over the stations ``x`` and any
condition dims ``C`` (e.g. speed x heading x frequency, as the encounter frequency depends on
all three), in the modes (sway, heave, roll) of ``seakeeping.sections``. The results have
shape ``(*C, 6, 6)`` in the DOF order surge..yaw about the origin (midship, calm waterline).
``U`` and ``w`` (encounter frequency, ``|w| > 0``: the caller floors it) broadcast against
``C``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SWAY, HEAVE, ROLL = 0, 1, 2
SURGE_ADDED_MASS_FRACTION = 0.05
"""Surge added mass as a fraction of the ship's mass: strip theory gives none; 5 % is the usual
estimate for slender hulls (e.g. Journee & Adegeest 2003, SEAWAY manual, section 'surge')."""


def trapezoid_weights(x: np.ndarray) -> np.ndarray:
    """Weights ``w`` with ``sum(w f) = int f dx`` by the trapezoidal rule on the stations."""
    dx = np.diff(x)
    w = np.zeros_like(x)
    w[:-1] += 0.5 * dx
    w[1:] += 0.5 * dx
    return w


def section_velocities(x: np.ndarray, w: np.ndarray, U: np.ndarray, rao: np.ndarray) -> np.ndarray:
    """Normal-velocity amplitudes of the sections in the 2D modes (sway, heave, roll) for the
    rigid-body motions ``rao`` ``(*C, 6)``, ``(n_x, *C, 3)`` (STF 1970 eqs. 10-13: the
    stream ``U`` over a section rotated in yaw or pitch adds to its velocity)::

        v_sway = i w (eta2 + x eta6) - U eta6,   v_heave = i w (eta3 - x eta5) + U eta5,
        v_roll = i w eta4

    ``w`` the encounter frequency and ``U`` broadcast against ``C``.
    """
    eta = np.moveaxis(rao, -1, 0)
    xs = x.reshape((-1,) + (1,) * (rao.ndim - 1))
    iw = 1j * w
    return np.stack([iw * (eta[1] + xs * eta[5]) - U * eta[5],
                     iw * (eta[2] - xs * eta[4]) + U * eta[4],
                     iw * eta[3] + 0 * xs], axis=-1)


@dataclass(frozen=True)
class StripIntegrals:
    """Moments of the sectional coefficients along the hull and their values at the aft end.

    ``a0 = int a dx``, ``a1 = int x a dx``, ``a2 = int x^2 a dx`` (and the same for ``b``);
    ``aA, bA`` the coefficients of the aftmost section at ``x_a`` (zero when the end terms are
    switched off; they vanish by themselves when the aftmost section is dry).
    """

    a0: np.ndarray
    a1: np.ndarray
    a2: np.ndarray
    b0: np.ndarray
    b1: np.ndarray
    b2: np.ndarray
    aA: np.ndarray
    bA: np.ndarray
    x_a: float

    @classmethod
    def of(cls, x: np.ndarray, a: np.ndarray, b: np.ndarray, end_terms: bool) -> StripIntegrals:
        """Integrate ``a, b`` of shape ``(n_x, ...)`` over the stations ``x``."""
        w = trapezoid_weights(x)
        shape = (-1,) + (1,) * (a.ndim - 1)
        moments = [(w * x**p).reshape(shape) for p in range(3)]
        end = 1.0 if end_terms else 0.0
        return cls(
            *(np.sum(m * a, axis=0) for m in moments),
            *(np.sum(m * b, axis=0) for m in moments),
            end * a[0], end * b[0], float(x[0]),
        )


def _pair(s: StripIntegrals, i: int, j: int) -> tuple[np.ndarray, ...]:
    return (s.a0[..., i, j], s.a1[..., i, j], s.a2[..., i, j], s.b0[..., i, j],
            s.b1[..., i, j], s.b2[..., i, j], s.aA[..., i, j], s.bA[..., i, j])


def _stf_pitch_like(
    s: StripIntegrals, i: int, j: int, U: np.ndarray, w: np.ndarray
) -> tuple[np.ndarray, ...]:
    """STF heave-pitch coefficients (STF 1970 eqs. 24-31) built on the 2D pair ``(i, j)``.

    Returns ``(A_tt, B_tt, A_tr, B_tr, A_rt, B_rt, A_rr, B_rr)`` for translation t and
    rotation r with the displacement ``eta_t - x eta_r`` (heave-pitch). Sway-yaw, with
    ``eta2 + x eta6``, is the same with the couplings' signs reversed. With ``r = U / w^2``::

        A33 = a0 - r bA                      B33 = b0 + U aA
        A35 = -a1 - r b0 + r xA bA - U r aA  B35 = -b1 + U a0 - U xA aA - U r bA
        A53 = -a1 + r b0 + r xA bA           B53 = -b1 - U a0 - U xA aA
        A55 = a2 + U r a0 - r xA^2 bA + U r xA aA
        B55 = b2 + U r b0 + U xA^2 aA + U r xA bA

    The aft-end terms follow from STF's pressure integral with Tuck's theorem, whose transom
    line integral ``U [n_j, phi_k]_A`` has one sign for every (j, k); the often reprinted
    ``- r xA bA`` and ``+ U xA aA`` in A53 and B53 restore the Timman-Newman symmetry of the
    terms linear in U (the U^2 end terms of A35, B35 stay unmatched either way) but are
    not what the integral gives, and they would break the balance of the sectional loads
    (``seakeeping.responses.loads``). Without aft-end terms Timman-Newman holds exactly.
    """
    a0, a1, a2, b0, b1, b2, aA, bA = _pair(s, i, j)
    xa = s.x_a
    r = U / w**2
    return (
        a0 - r * bA,
        b0 + U * aA,
        -a1 - r * b0 + r * xa * bA - U * r * aA,
        -b1 + U * a0 - U * xa * aA - U * r * bA,
        -a1 + r * b0 + r * xa * bA,
        -b1 - U * a0 - U * xa * aA,
        a2 + U * r * a0 - r * xa**2 * bA + U * r * xa * aA,
        b2 + U * r * b0 + U * xa**2 * aA + U * r * xa * bA,
    )


def _osm_pitch_like(
    s: StripIntegrals, i: int, j: int, U: np.ndarray, w: np.ndarray
) -> tuple[np.ndarray, ...]:
    """Ordinary Strip Method coefficients of a (translation, rotation) pair, same layout.

    The sectional force of the relative-motion ("momentum") theory (Korvin-Kroukovsky &
    Jacobs 1957; Nagamoto et al., MHI, Table 2) is ``f = -D/Dt(a v) - b v`` with
    ``D/Dt = d/dt - U d/dx`` and the section's vertical velocity
    ``v = d/dt(eta_t - x eta_r) + U eta_r``. Integrating over the hull, the bow section dry,
    gives damping terms and speed-dependent restoring terms ``C_U`` proportional to the
    displacement; the latter are folded into the added mass as ``-C_U / w^2`` (``r = U/w^2``)::

        A_tt = a0                            B_tt = b0 + U aA
        A_tr = -a1 - r b0 - U r aA           B_tr = -b1 + U a0 - U xA aA
        A_rt = -a1                           B_rt = -b1 - U a0 - U xA aA
        A_rr = a2 + r b1 + U r a0 + U r xA aA   B_rr = b2 + U xA^2 aA
    """
    a0, a1, a2, b0, b1, b2, aA, _ = _pair(s, i, j)
    xa = s.x_a
    r = U / w**2
    zero = 0.0 * r
    return (
        a0 + zero,
        b0 + U * aA,
        -a1 - r * b0 - U * r * aA,
        -b1 + U * a0 - U * xa * aA,
        -a1 + zero,
        -b1 - U * a0 - U * xa * aA,
        a2 + r * b1 + U * r * a0 + U * r * xa * aA,
        b2 + U * xa**2 * aA,
    )


def _roll_terms(
    s: StripIntegrals, U: np.ndarray, w: np.ndarray, theory: str
) -> tuple[np.ndarray, ...]:
    """Sway-roll and roll-roll terms (STF eqs. 45-50): ``A24, B24, A44, B44``, and the
    roll-yaw pair from the sway-roll coupling (as sway-yaw is built on sway-sway)."""
    a0c, _, _, b0c, _, _, aAc, bAc = _pair(s, SWAY, ROLL)
    a0r, _, _, b0r, _, _, aAr, bAr = _pair(s, ROLL, ROLL)
    r = U / w**2
    if theory == "stf":
        return (a0c - r * bAc, b0c + U * aAc, a0r - r * bAr, b0r + U * aAr)
    return (a0c + 0 * r, b0c + U * aAc, a0r + 0 * r, b0r + U * aAr)


def global_radiation(
    x: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    U: np.ndarray,
    w: np.ndarray,
    theory: str = "stf",
    end_terms: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Global 6x6 added mass ``A`` and damping ``B`` (surge left zero) by strip integration.

    ``theory`` is ``"stf"`` (Salvesen, Tuck & Faltinsen 1970, with the aft-end terms when
    ``end_terms``) or ``"osm"`` (the Ordinary Strip Method). Heave-pitch use the heave 2D
    coefficients, sway-yaw the sway ones, roll and its couplings the roll and sway-roll ones.
    """
    s = StripIntegrals.of(x, a, b, end_terms)
    pitch_like = _stf_pitch_like if theory == "stf" else _osm_pitch_like
    shape = np.broadcast_shapes(s.a0.shape[:-2], np.shape(U), np.shape(w))
    A = np.zeros((*shape, 6, 6))
    B = np.zeros((*shape, 6, 6))
    # heave (2) - pitch (4): displacement eta3 - x eta5
    t = pitch_like(s, HEAVE, HEAVE, U, w)
    for (p, q), k in (((2, 2), 0), ((2, 4), 2), ((4, 2), 4), ((4, 4), 6)):
        A[..., p, q], B[..., p, q] = t[k], t[k + 1]
    # sway (1) - yaw (5): displacement eta2 + x eta6, i.e. eta5 -> -eta6
    t = pitch_like(s, SWAY, SWAY, U, w)
    for (p, q), k, sign in (((1, 1), 0, 1), ((1, 5), 2, -1), ((5, 1), 4, -1), ((5, 5), 6, 1)):
        A[..., p, q], B[..., p, q] = sign * t[k], sign * t[k + 1]
    # roll (3) - yaw (5): built on the sway-roll coupling like sway-yaw on sway
    t = pitch_like(s, SWAY, ROLL, U, w)
    A[..., 3, 5], B[..., 3, 5] = -t[2], -t[3]  # roll due to yaw, like sway due to yaw
    A[..., 5, 3], B[..., 5, 3] = -t[4], -t[5]  # yaw due to roll, like yaw due to sway
    a24, b24, a44, b44 = _roll_terms(s, U, w, theory)
    A[..., 1, 3] = A[..., 3, 1] = a24
    B[..., 1, 3] = B[..., 3, 1] = b24
    A[..., 3, 3], B[..., 3, 3] = a44, b44
    return A, B
