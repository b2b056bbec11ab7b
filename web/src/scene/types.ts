/**
 * The parts of the SPEC §6 result document (and the §2 input document) that the 3D view and the
 * plots read. Structural types only: the generated API client's types are assignable to them.
 *
 * Units are those of the document: lengths in mm, angles in deg, forces in N, torques in N·m,
 * time in s. Vectors are `[x, y, z]` in ΣB (x forward, y left, z up) unless the key says `_F`.
 * Leg arrays have length 4 in leg order 1 FL, 2 BL, 3 FR, 4 BR (leg i at index i-1).
 */

/** A vector `[x, y, z]` [mm] (or [N]). */
export type Vec3 = [number, number, number]

/** Phase labels of SPEC §6.3, in schedule order (SPEC §3.4). */
export const PHASE_LABELS = ['INIT', 'SU1', 'BL', 'SU2', 'BR', 'SU3', 'FL', 'SU4', 'FR'] as const
export type PhaseLabel = (typeof PHASE_LABELS)[number]

/** `legs.section` of SPEC §2.5 [mm]. */
export type Section =
  | { type: 'rect_solid'; a_mm: number; b_mm: number }
  | { type: 'rect_hollow'; a1_mm: number; b1_mm: number; a2_mm: number; b2_mm: number }
  | { type: 'circ_solid'; D_mm: number }
  | { type: 'circ_hollow'; D1_mm: number; D2_mm: number }

/** The SPEC §2.1 input document (normalised: every key present), as echoed in `result.input`. */
export interface DesignInput {
  frame: { material: string; length_mm: number; width_mm: number }
  legs: { material: string; section: Section; L1_mm: number; L2_mm: number }
  slope_deg: number
  layout: Record<string, string>
  swing_trajectory?: string
  gravity?: { environment: string; g_mps2?: number | null }
  gait?: Record<string, number | null>
  dt_s?: number
  s_ref?: number
  timeseries_stride?: number
}

/** One element of `summary.stages` (SPEC §6.2). */
export interface StageSummary {
  index: number
  name: string
  swing_leg: number
  support_legs: number[]
  t_support_start_s: number
  t_swing_start_s: number
  t_end_s: number
  body_start_mm: Vec3
  body_target_mm: Vec3
  body_target_segment_mm?: [number, number]
  s_max_mm: number
  step_length_mm: number
  swing_foot_start_mm?: Vec3
  swing_foot_end_mm?: Vec3
  incircle_radius_mm: number
  mean_margin_support_mm: number | null
  mean_margin_swing_mm: number | null
  min_margin_support_mm?: number | null
  min_margin_swing_mm?: number | null
}

/** `summary.first_exit` (SPEC §6.2). */
export interface FirstExit {
  t_s: number
  sample_index: number
  stage: number
  phase: string
  phase_label: string
  reason: 'zmp_outside' | 'lift_off'
  margin_mm: number | null
  zmp_mm: Vec3 | null
}

/** `summary.unreachable` (SPEC §6.2). */
export interface Unreachable {
  t_s: number
  sample_index: number
  stage: number
  phase: string
  phase_label: string
  leg: number
  reason: 'too_far' | 'too_near' | 'feet_crossed'
  hip_foot_distance_mm: number
}

/** `timeseries` of SPEC §6.3; the evaluation keys are absent for `unreachable` runs. */
export interface Timeseries {
  sample_index: number[]
  t_s: number[]
  stage: number[]
  phase: string[]
  phase_label: string[]
  swing_leg: number[]
  body_center_mm: Vec3[]
  pitch_deg: number[]
  hip_mm: Vec3[][]
  knee_mm: Vec3[][]
  foot_mm: Vec3[][]
  alpha_deg: number[][]
  beta_deg: number[][]
  com_mm: Vec3[]
  com_acc_mm_s2?: Vec3[]
  zmp_mm?: (Vec3 | null)[]
  margin_mm?: (number | null)[]
  joint_torque_Nm?: [number, number][][]
  contact_force_B_N?: Vec3[][]
  contact_force_F_N?: Vec3[][]
}

/** The SPEC §6 result document, as far as the walk panel reads it. */
export interface ResultDocument {
  schema_version?: string
  status: 'completed' | 'fell' | 'unreachable'
  input: DesignInput
  summary: {
    gravity_mps2?: number
    frame_com_F_mm?: Vec3
    initial?: Record<string, unknown>
    stages: StageSummary[]
    s_bar: number | null
    fell: boolean
    first_exit: FirstExit | null
    unreachable: Unreachable | null
    [key: string]: unknown
  }
  timeseries: Timeseries
  extensions?: unknown
}
