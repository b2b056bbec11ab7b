// The SPEC §2.1 input document as the browser edits it, with the UI defaults of SPEC §2.
import { DEFAULT_INPUT } from "./generated/fields";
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

/**
 * The SPEC §2 defaults, the engine's default document (the layout has none: the student places at
 * least three instruments; H and h_max follow the legs, SPEC §2.11).
 */
export function defaultDocument(): InputDocument {
  return cloneDocument(DEFAULT_INPUT);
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
