"""Write the compact-view fixture that web/src/api/columns.test.ts decodes (issue 10).

``python scripts/columns_fixture.py``: web/src/api/fixtures/columns-lift-off.bin (the message for
the lift-off design of the engine tests, every sample) and .json (what a decoder must return).
"""
from __future__ import annotations

import json
from pathlib import Path

import quadlab
from quadlab.service import columns

LIFT_OFF = {"frame": {"material": "aluminium_alloy", "length_mm": 600.0, "width_mm": 400.0},
            "legs": {"material": "steel", "L1_mm": 320.0, "L2_mm": 360.0,
                     "section": {"type": "rect_solid", "a_mm": 20.0, "b_mm": 69.0}},
            "slope_deg": 0.0, "layout": {"1": "camera", "2": "mass_spectrometer", "3": "robotic_arm"},
            "gravity": {"environment": "moon"}, "dt_s": 0.1,
            "gait": {"T_su_s": 1.0, "T_sw_s": 1.0, "a1": 0.75, "a2": 0.0625, "k_S": 0.5, "mu": 0.0}}

if __name__ == "__main__":
    out = Path(__file__).resolve().parents[1] / "web" / "src" / "api" / "fixtures"
    out.mkdir(parents=True, exist_ok=True)
    message = columns.encode(quadlab.simulate(LIFT_OFF), ("timeseries",))
    (out / "columns-lift-off.bin").write_bytes(message)
    (out / "columns-lift-off.json").write_text(json.dumps(columns.decode(message), ensure_ascii=False) + "\n")
    print(f"{len(message)} bytes")
