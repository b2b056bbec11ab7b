// The parts of the SPEC §6 result document that the step screens read (mm, deg, kg, N, N·m, s).
export type Vec3 = [number, number, number];

export interface StageResult {
  index: number;
  name: string;
  swing_leg: number;
  support_legs: number[];
  t_support_start_s: number;
  t_swing_start_s: number;
  t_end_s: number;
  body_start_mm: Vec3;
  body_target_mm: Vec3;
  s_max_mm: number;
  step_length_mm: number;
  swing_foot_start_mm: Vec3;
  swing_foot_end_mm: Vec3;
  incircle_radius_mm: number;
  mean_margin_support_mm: number | null;
  mean_margin_swing_mm: number | null;
  min_margin_support_mm?: number | null;
  min_margin_swing_mm?: number | null;
  peak_abs_joint_torque_Nm?: number[][] | null;
}

export interface FirstExitResult {
  t_s: number;
  sample_index: number;
  stage: number;
  phase: string;
  phase_label: string;
  reason: "zmp_outside" | "lift_off";
  margin_mm: number | null;
  zmp_mm: Vec3 | null;
}

export interface UnreachableResult {
  t_s: number;
  sample_index: number;
  stage: number;
  phase: string;
  phase_label: string;
  leg: number;
  reason: "too_far" | "too_near" | "feet_crossed";
  hip_foot_distance_mm: number;
}

export interface SummaryResult {
  gravity_mps2: number;
  masses_kg: { frame_plate: number; instruments: number; frame_loaded: number; thigh: number; shank: number; total: number };
  leg_section_area_mm2: number;
  frame_com_F_mm: Vec3;
  friction_ratio_k_f: number;
  k_T: number;
  k_h: number;
  initial: {
    body_center_mm: Vec3;
    pitch_deg: number;
    foot_mm: Vec3[];
    knee_mm: Vec3[];
    hip_mm: Vec3[];
    alpha_deg: number[];
    beta_deg: number[];
    com_mm: Vec3;
  };
  stages: StageResult[];
  s_bar: number | null;
  fell: boolean;
  first_exit: FirstExitResult | null;
  unreachable: UnreachableResult | null;
  peak_abs_joint_torque_Nm: number[][] | null;
  score: { stability_points: number; s_ref: number; dt_s: number; stability_points_rounded: number };
}

export interface ResultDoc {
  schema_version: string;
  status: "completed" | "fell" | "unreachable";
  input: Record<string, unknown>;
  summary: SummaryResult;
  timeseries: Record<string, unknown[]>;
  extensions: { summary: Record<string, unknown>; timeseries: Record<string, unknown[]> };
}

/** Largest |value| of a (nested) numeric array, ignoring nulls (NaN if none). */
export function peakAbs(values: unknown): number {
  let best = Number.NaN;
  const visit = (v: unknown) => {
    if (Array.isArray(v)) v.forEach(visit);
    else if (typeof v === "number" && Number.isFinite(v)) best = Number.isNaN(best) ? Math.abs(v) : Math.max(best, Math.abs(v));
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
  return ({ completed: "result.completed", fell: "result.statusFell", unreachable: "result.statusUnreachable" } as Record<string, string>)[status] ?? "result.status";
}
