// Reading the result document (SPEC §6) for the knowledge-point pages: one sample of a time
// series, the run's inputs, the cursor's nearest sample. Every number is the engine's; this file
// only picks them out (no physics here).
import type { DesignInput, ResultDoc, Vec3 } from "../../model/result";

/** The run's normalised inputs (SPEC §6.1 `input`) the pages print, in the document's units. */
export interface RunInputs {
  L1_mm: number;
  L2_mm: number;
  g_mps2: number;
  T_su_s: number;
  T_sw_s: number;
  slope_deg: number;
  length_mm: number;
  width_mm: number;
  dt_s: number;
}

export function runInputs(r: ResultDoc): RunInputs {
  const inp: Partial<DesignInput> = r.input;
  return {
    L1_mm: Number(inp.legs?.L1_mm),
    L2_mm: Number(inp.legs?.L2_mm),
    g_mps2: Number(inp.gravity?.g_mps2 ?? r.summary.gravity_mps2),
    T_su_s: Number(inp.gait?.T_su_s),
    T_sw_s: Number(inp.gait?.T_sw_s),
    slope_deg: Number(inp.slope_deg),
    length_mm: Number(inp.frame?.length_mm),
    width_mm: Number(inp.frame?.width_mm),
    dt_s: Number(inp.dt_s ?? r.summary.score.dt_s),
  };
}

/** Number of samples in the document's time series. */
export function sampleCount(r: ResultDoc): number {
  return (r.timeseries.t_s ?? []).length;
}

/** The series `key` of `timeseries` (or of `extensions.timeseries`), or null if the run has none. */
export function series<T = unknown>(r: ResultDoc, key: string): T[] | null {
  const s =
    (r.timeseries as Record<string, unknown[] | undefined>)[key] ??
    (r.extensions?.timeseries as Record<string, unknown[]> | undefined)?.[key];
  return Array.isArray(s) && s.length > 0 ? (s as T[]) : null;
}

/** Value of series `key` at sample index `i` (an index into the written series), or null. */
export function at<T = unknown>(r: ResultDoc, key: string, i: number): T | null {
  const s = series<T>(r, key);
  if (!s || i < 0 || i >= s.length) return null;
  const v = s[i];
  return v === undefined ? null : v;
}

/** Index of the written sample nearest to time `t` (s); the series' times are increasing. */
export function nearestIndex(times: readonly number[], t: number): number {
  if (times.length === 0) return -1;
  let lo = 0;
  let hi = times.length - 1;
  if (t <= times[lo]) return lo;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return t - times[lo] <= times[hi] - t ? lo : hi;
}

/** One sample of the kinematic and textbook series (SPEC §6.3), mm, deg, mm/s², N, N·m. */
export interface Sample {
  index: number;
  j: number;
  t: number;
  stage: number;
  phase: string;
  phaseLabel: string;
  swingLeg: number;
  O: Vec3;
  pitchDeg: number;
  hip: Vec3[];
  knee: Vec3[];
  foot: Vec3[];
  alphaDeg: number[];
  betaDeg: number[];
  com: Vec3;
  comAcc: Vec3 | null;
  zmp: Vec3 | null;
  margin: number | null;
  torque: number[][] | null;
  forceB: Vec3[] | null;
  forceF: Vec3[] | null;
}

export function sampleAt(r: ResultDoc, i: number): Sample | null {
  if (i < 0 || i >= sampleCount(r)) return null;
  const g = <T>(k: string) => at<T>(r, k, i) as T;
  return {
    index: i,
    j: Number(g<number>("sample_index")),
    t: Number(g<number>("t_s")),
    stage: Number(g<number>("stage")),
    phase: String(g<string>("phase")),
    phaseLabel: String(g<string>("phase_label")),
    swingLeg: Number(g<number>("swing_leg")),
    O: g<Vec3>("body_center_mm"),
    pitchDeg: Number(g<number>("pitch_deg")),
    hip: g<Vec3[]>("hip_mm"),
    knee: g<Vec3[]>("knee_mm"),
    foot: g<Vec3[]>("foot_mm"),
    alphaDeg: g<number[]>("alpha_deg"),
    betaDeg: g<number[]>("beta_deg"),
    com: g<Vec3>("com_mm"),
    comAcc: at<Vec3>(r, "com_acc_mm_s2", i),
    zmp: at<Vec3>(r, "zmp_mm", i),
    margin: at<number>(r, "margin_mm", i),
    torque: at<number[][]>(r, "joint_torque_Nm", i),
    forceB: at<Vec3[]>(r, "contact_force_B_N", i),
    forceF: at<Vec3[]>(r, "contact_force_F_N", i),
  };
}
