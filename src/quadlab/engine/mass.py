"""Masses and the loaded-frame centre of mass (SPEC §4.1–§4.2)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from quadlab.engine.design import Design
from quadlab.engine.frames import cell_centres


@dataclass(frozen=True)
class MassProperties:
    """Mass properties of a design (SPEC §4.1–§4.2).

    Attributes
    ----------
    m_body, m_instr, m_G : float
        Frame plate, placed instruments, loaded frame [kg].
    m1, m2 : float
        Thigh and shank mass of each leg [kg].
    M_tot : float
        Total robot mass [kg].
    p_G_F : ndarray, shape (3,)
        ^F p_G, the loaded-frame CoM in ΣF [m].
    """

    m_body: float
    m_instr: float
    m_G: float
    m1: float
    m2: float
    M_tot: float
    p_G_F: np.ndarray


def mass_properties(design: Design) -> MassProperties:
    """Masses of §4.1 and ^F p_G of §4.2; only the placed instruments count (Erratum G§4.1 ①)."""
    m_body = design.rho1 * design.l * design.w * design.d
    m_instr = float(np.sum(design.cell_mass))
    m_G = m_body + m_instr
    m1 = design.rho2 * design.A_s * design.L1
    m2 = design.rho2 * design.A_s * design.L2
    M_tot = m_G + 4.0 * (m1 + m2)
    # m_body sits at ^F O = 0, so it only enters the denominator.
    p_G_F = design.cell_mass @ cell_centres(design.l, design.w) / m_G
    p_G_F[2] = 0.0
    return MassProperties(m_body, m_instr, m_G, m1, m2, M_tot, p_G_F)
