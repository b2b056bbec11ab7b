// The SPEC §2.1 input document as the browser edits it, with the UI defaults of SPEC §2.
import type { components } from "./generated/openapi";

/**
 * The SPEC §2.1 input document as a client sends it: OpenAPI's `InputDocument`, the request body of
 * POST /api/simulations, /api/designs and /api/replays (made from the field table,
 * src/quadlab/engine/fields.py). The echoed `result.input` and the form's document are both one.
 */
export type InputBody = components["schemas"]["InputDocument"];
type Gait = NonNullable<InputBody["gait"]>;

/** `legs.section` as the form edits it: a SPEC §2.5 section whose parameters are also read by name. */
export type SectionDoc = InputBody["legs"]["section"] & { [param: string]: number | string };

/** The document the form edits: an {@link InputBody} with every object present (T_s is never set). */
export interface InputDocument extends Omit<InputBody, "legs" | "gait" | "gravity"> {
  legs: Omit<InputBody["legs"], "section"> & { section: SectionDoc };
  gait: Omit<Gait, "H_mm" | "h_max_mm" | "T_s"> & { H_mm: number | null; h_max_mm: number | null };
  gravity: NonNullable<InputBody["gravity"]>;
}

/** SPEC §2 defaults (the layout has none: the student places at least three instruments). */
export function defaultDocument(): InputDocument {
  return {
    frame: { material: "aluminium_alloy", length_mm: 900, width_mm: 600 },
    legs: {
      material: "titanium_alloy",
      section: { type: "rect_solid", a_mm: 30, b_mm: 40 },
      L1_mm: 380,
      L2_mm: 420,
    },
    slope_deg: 10,
    layout: {},
    swing_trajectory: "rectangle",
    gravity: { environment: "moon" },
    gait: { T_su_s: 10, T_sw_s: 10, H_mm: null, h_max_mm: null, a1: 0.5, a2: 0.25, k_S: 0.4, mu: 0.1 },
    dt_s: 0.01,
    s_ref: 1.0,
    timeseries_stride: 1,
  };
}

/**
 * The form's document of a sent one (a shared design, an attempt's saved design, a draft): what it
 * leaves out takes the SPEC §2 defaults; gait keys it leaves out too, and T_s is dropped (the form
 * derives it, SPEC §2.11).
 */
export function completeDocument(body: Partial<InputBody>): InputDocument {
  const def = defaultDocument();
  const { T_s: _derived, ...gait }: Partial<Gait> = body.gait ?? {};
  void _derived;
  return cloneDocument({
    ...def,
    ...body,
    legs: body.legs ? { ...body.legs, section: body.legs.section as SectionDoc } : def.legs,
    gait: { ...def.gait, ...gait, H_mm: gait.H_mm ?? null, h_max_mm: gait.h_max_mm ?? null },
    gravity: body.gravity ?? def.gravity,
  });
}

/** Deep copy through JSON (the document is plain JSON data). */
export function cloneDocument(doc: InputDocument): InputDocument {
  return JSON.parse(JSON.stringify(doc)) as InputDocument;
}

/** The document sent to POST /api/simulations: `g_mps2` only for a custom environment. */
export function requestDocument(doc: InputDocument, stride: number): InputDocument {
  const out = cloneDocument(doc);
  if (out.gravity.environment !== "custom") delete out.gravity.g_mps2;
  out.timeseries_stride = stride;
  return out;
}
