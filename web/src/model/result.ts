/**
 * The SPEC §6 result document in TypeScript: the one home of its types for the whole front end
 * (scene, charts, walk panel, views, stores, teacher pages). Structural types: the API client's
 * bodies and the fixtures (web/src/__fixtures__) are assignable to them.
 *
 * Units are those of the document: lengths in mm, angles in deg, masses in kg, forces in N,
 * torques in N·m, time in s. Vectors are `[x, y, z]` in ΣB (x forward, y left, z up) unless the
 * key says `_F`. Leg arrays have length 4 in leg order 1 FL, 2 BL, 3 FR, 4 BR (leg i at index i-1).
 */

import type { components } from "./generated/openapi";
import { PHASE_LABELS } from "./generated/catalog";

type Schemas = components["schemas"];

/** The SPEC §6 result document (OpenAPI's `ResultDocument`, made from src/quadlab/engine/result.py). */
export type ResultDoc = Schemas["ResultDocument"];
/** `summary` of SPEC §6.2. */
export type Summary = ResultDoc["summary"];
/** One element of `summary.stages` (SPEC §6.2). */
export type StageSummary = Summary["stages"][number];
/** `summary.first_exit` (SPEC §6.2). */
export type FirstExit = NonNullable<Summary["first_exit"]>;
/** `summary.unreachable` (SPEC §6.2). */
export type Unreachable = NonNullable<Summary["unreachable"]>;
/** `timeseries` of SPEC §6.3 (one entry per kept sample); the evaluation keys are absent for `unreachable` runs. */
export type Timeseries = ResultDoc["timeseries"];
/** The SPEC §2.1 input document as echoed in `result.input` (normalised: every key present). */
export type DesignInput = ResultDoc["input"];
/** `legs.section` of SPEC §2.5 as echoed in `result.input` [mm]. */
export type Section = DesignInput["legs"]["section"];
export type RunStatus = ResultDoc["status"];
/** The MuJoCo physics replay section (`replay` of quadlab.replay's document). */
export type ReplaySection = Schemas["Result_replay"];

/** A vector `[x, y, z]` [mm] (or [N], [mm/s²]). */
export type Vec3 = Schemas["Result_vec3"];

/** Phase labels of SPEC §6.3, in schedule order (SPEC §3.4); INIT is the initial pose. */
export { PHASE_LABELS };
export type PhaseLabel = (typeof PHASE_LABELS)[number];

/** Largest |value| of a (nested) numeric array, ignoring nulls (NaN if none). */
export function peakAbs(values: unknown): number {
  let best = Number.NaN;
  const visit = (v: unknown) => {
    if (Array.isArray(v)) v.forEach(visit);
    else if (typeof v === "number" && Number.isFinite(v))
      best = Number.isNaN(best) ? Math.abs(v) : Math.max(best, Math.abs(v));
  };
  visit(values);
  return best;
}

/** Smallest value of a numeric series, ignoring nulls (NaN if none). */
export function minOf(values: unknown): number {
  let best = Number.NaN;
  const visit = (v: unknown) => {
    if (Array.isArray(v)) v.forEach(visit);
    else if (typeof v === "number" && Number.isFinite(v)) best = Number.isNaN(best) ? v : Math.min(best, v);
  };
  visit(values);
  return best;
}

export interface GravityFigures {
  status: string;
  s_bar: number | null;
  min_margin_mm: number;
  zmp_offset_mm: number;
  peak_torque_Nm: number;
}

/**
 * Figures compared across gravities: the smallest margin, the largest horizontal distance between
 * the ZMP and the CoM projection (the inertial shift), and the largest joint torque.
 */
export function gravityFigures(r: ResultDoc): GravityFigures {
  const zmp = (r.timeseries.zmp_mm ?? []) as (Vec3 | null)[];
  const com = (r.timeseries.com_mm ?? []) as Vec3[];
  let off = Number.NaN;
  zmp.forEach((z, i) => {
    if (!z || !com[i]) return;
    const d = Math.hypot(z[0] - com[i][0], z[1] - com[i][1]);
    off = Number.isNaN(off) ? d : Math.max(off, d);
  });
  return {
    status: r.status,
    s_bar: r.summary.s_bar,
    min_margin_mm: minOf(r.timeseries.margin_mm),
    zmp_offset_mm: off,
    peak_torque_Nm: peakAbs(r.summary.peak_abs_joint_torque_Nm),
  };
}

/** i18n key of a run status for display (the status code itself stays in data attributes). */
export function statusKey(status: string): string {
  return (
    (
      { completed: "result.completed", fell: "result.statusFell", unreachable: "result.statusUnreachable" } as Record<
        string,
        string
      >
    )[status] ?? "result.status"
  );
}
