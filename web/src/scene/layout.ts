/**
 * Display geometry read from the design (SPEC §2.4–§2.5, §3.3, §3.6), in ΣF and mm.
 *
 * These are placements of the drawn parts, not results: every result (positions, angles, ZMP …)
 * comes from the engine's document.
 */
import {
  cellCentreF,
  FRAME_THICKNESS_MM,
  HIP_FACTORS,
  INSTRUMENTS,
  type InstrumentKey,
} from "../model/generated/catalog";
import type { InputBody } from "../model/document";
import type { Section, Vec3 } from "../model/result";

/** Frame plate thickness d [mm] (SPEC §2.4, fixed; the engine's catalogue). */
export const PLATE_THICKNESS_MM = FRAME_THICKNESS_MM;

/**
 * Centre of grid cell j in ΣF [mm] (SPEC §3.6), the engine's cell centres (grid orientation
 * included): ᶠp_j = ((1 - r_j) l/3, (1 - c_j) w/3, 0), r_j = ⌊(j-1)/3⌋, c_j = (j-1) mod 3.
 *
 * @param cell - Cell id 1…9.
 * @param l - Frame length [mm].
 * @param w - Frame width [mm].
 */
export const cellCenterF: (cell: number, l: number, w: number) => Vec3 = cellCentreF;

/**
 * Hip offset ᶠOQ_i [mm] (SPEC §3.3): legs 1 FL (+,+), 2 BL (-,+), 3 FR (+,-), 4 BR (-,-).
 *
 * @param leg - Leg number 1…4.
 */
export function hipOffsetF(leg: number, l: number, w: number): Vec3 {
  const k = HIP_FACTORS[leg - 1];
  if (!Number.isInteger(leg) || k === undefined) throw new RangeError(`leg must be 1…4, got ${leg}`);
  return [k[0] * l, k[1] * w, 0];
}

/** Outline of a leg section as drawn [mm]: a box a × b or a cylinder of diameter D, maybe hollow. */
export type SectionShape =
  | { kind: "box"; sagittal: number; lateral: number; inner?: { sagittal: number; lateral: number } }
  | { kind: "cylinder"; diameter: number; innerDiameter?: number };

/**
 * The drawn outline of a `legs.section` (SPEC §2.5).
 *
 * Decision (display only; the spec leaves the orientation open): for rectangles, `a` runs
 * across the leg plane (lateral, Y_F) and `b` in the leg plane (sagittal).
 */
export function sectionShape(section: Section): SectionShape {
  switch (section.type) {
    case "rect_solid":
      return { kind: "box", sagittal: section.b_mm, lateral: section.a_mm };
    case "rect_hollow":
      return {
        kind: "box",
        sagittal: section.b1_mm,
        lateral: section.a1_mm,
        inner: { sagittal: section.b2_mm, lateral: section.a2_mm },
      };
    case "circ_solid":
      return { kind: "cylinder", diameter: section.D_mm };
    case "circ_hollow":
      return { kind: "cylinder", diameter: section.D1_mm, innerDiameter: section.D2_mm };
    default: {
      const t = (section as { type?: unknown }).type;
      throw new RangeError(
        `legs.section.type must be rect_solid, rect_hollow, circ_solid or circ_hollow, got ${String(t)}`,
      );
    }
  }
}

/** A placed instrument: its cell, key and centre in ΣF [mm]. */
export interface PlacedInstrument {
  cell: number;
  key: string;
  centerF: Vec3;
}

/** The instruments of `design.layout` with their cell centres, sorted by cell. */
export function placedInstruments(design: InputBody): PlacedInstrument[] {
  const { length_mm: l, width_mm: w } = design.frame;
  return Object.entries(design.layout)
    .map(([cell, key]) => ({ cell: Number(cell), key, centerF: cellCenterF(Number(cell), l, w) }))
    .sort((a, b) => a.cell - b.cell);
}

/**
 * Edge length of the drawn block of an instrument [mm]: a cube whose volume grows with the mass
 * (display only), 60 mm for the 3 kg camera, 120 mm for the 20 kg arm at most; never wider than
 * 80 % of a grid cell.
 */
export function instrumentBlockSize(key: string, l: number, w: number): number {
  const m = INSTRUMENTS[key as InstrumentKey]?.mass_kg ?? 5;
  const edge = 60 * Math.cbrt(m / 3);
  return Math.min(edge, 120, (0.8 * Math.min(l, w)) / 3);
}
