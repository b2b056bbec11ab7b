"""The frozen robot description: a validated design in SI units (SPEC §2, §3.1).

Produced only by :func:`quadlab.engine.inputs.validate`; everything that changes over time lives
in arrays computed from it (the pinocchio ``model`` / ``data`` split).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Design:
    """A valid input document, converted to SI.

    Attributes
    ----------
    rho1, rho2 : float
        Frame and leg densities [kg/m³].
    l, w, d : float
        Frame length, width and thickness [m].
    section : str
        Leg cross-section type (SPEC §2.5).
    A_s : float
        Leg section area [m²].
    L1, L2 : float
        Thigh and shank lengths [m].
    theta : float
        Slope angle [rad].
    cell_mass : ndarray, shape (9,)
        Instrument mass in grid cell j at index j-1 [kg] (0 for an empty cell).
    trajectory : str
        ``rectangle``, ``triangle`` or ``ellipse``.
    g : float
        Gravity magnitude [m/s²].
    T_su, T_sw : float
        Support and swing phase durations [s].
    H, h_max : float
        Body height above the slope and foot lift height, resolved [m].
    a1, a2, k_S, mu : float
        Swing time fractions, step-length coefficient, friction coefficient [-].
    dt : float
        Sampling step [s].
    s_ref : float
        Stability value for full stability points [-].
    stride : int
        Output decimation of the time series (SPEC §6.3).
    input : dict
        The normalised input document of SPEC §6.1 (input units, defaults filled).
    """

    rho1: float
    rho2: float
    l: float
    w: float
    d: float
    section: str
    A_s: float
    L1: float
    L2: float
    theta: float
    cell_mass: np.ndarray
    trajectory: str
    g: float
    T_su: float
    T_sw: float
    H: float
    h_max: float
    a1: float
    a2: float
    k_S: float
    mu: float
    dt: float
    s_ref: float
    stride: int
    input: dict[str, Any]
