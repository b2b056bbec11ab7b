// The teacher page's model: the class settings form (SPEC §2.11 ranges), the results table, the
// tokens kept in localStorage. Pure functions; the component only renders them.
import type { Schemas } from "../api/client";
import { STEP_IDS, type StepId } from "../model/steps";
import { inRange, rangeText, type FieldError, type Range } from "../model/validate";

export type ClassSettings = Schemas["TeacherSettings"];
export type AttemptSummary = Schemas["AttemptSummary"];

const TOL = 1e-9; // SPEC §2.11 tolerance on the quotient T/Δt

/**
 * The settings a teacher may fix, with their SPEC §2.11 ranges. H and h_max depend on the
 * student's legs (L1 320 – 420 mm, L2 360 – 480 mm, SPEC §2.5): the page accepts the widest
 * envelope, 0.25·680 – 0.90·900 mm and (0, 480/2] mm; each student's run checks the exact range.
 */
export const SETTING_FIELDS: { field: string; range: Range }[] = [
  { field: "gait.T_su_s", range: { lo: 1, hi: 60, unit: "s" } },
  { field: "gait.T_sw_s", range: { lo: 1, hi: 60, unit: "s" } },
  { field: "gait.H_mm", range: { lo: 0.25 * (320 + 360), hi: 0.9 * (420 + 480), unit: "mm" } },
  { field: "gait.h_max_mm", range: { lo: 0, hi: 480 / 2, loOpen: true, unit: "mm" } },
  { field: "gait.a1", range: { lo: 0, hi: 1, loOpen: true, hiOpen: true, unit: "none" } },
  { field: "gait.a2", range: { lo: 0, hi: 1, loOpen: true, hiOpen: true, unit: "none" } },
  { field: "gait.k_S", range: { lo: 0, hi: 1, loOpen: true, unit: "none" } },
  { field: "gait.mu", range: { lo: 0, hi: 2, unit: "none" } },
  { field: "dt_s", range: { lo: 0.001, hi: 0.1, unit: "s" } },
  { field: "s_ref", range: { lo: 0, hi: 2, loOpen: true, unit: "none" } },
  { field: "rel_tol", range: { lo: 0, hi: 0.1, loOpen: true, unit: "none" } },
];

/** The form: each setting's text as typed ("" = not set, the student's value or the default counts). */
export type SettingsForm = Record<string, string>;

export interface ClassForm {
  name: string;
  teacher_name: string;
  settings: SettingsForm;
}

export function emptyForm(): ClassForm {
  return { name: "", teacher_name: "", settings: Object.fromEntries(SETTING_FIELDS.map((f) => [f.field, ""])) };
}

/** The numbers the teacher set (a field left empty is absent; text that is not a number is NaN). */
export function parsedSettings(form: SettingsForm): Record<string, number> {
  const out: Record<string, number> = {};
  for (const { field } of SETTING_FIELDS) {
    const text = (form[field] ?? "").trim();
    if (text !== "") out[field] = Number(text);
  }
  return out;
}

/** Every error of the form, in the order of SETTING_FIELDS, bilingual, with the allowed range. */
export function validateForm(form: ClassForm): FieldError[] {
  const errors: FieldError[] = [];
  if (!form.name.trim()) {
    errors.push({ field: "name", code: "E_REQUIRED", message: "请填写班级名称", message_en: "enter the class name" });
  }
  if (!form.teacher_name.trim()) {
    errors.push({ field: "teacher_name", code: "E_REQUIRED", message: "请填写教师姓名", message_en: "enter the teacher's name" });
  }
  const v = parsedSettings(form.settings);
  const ok: Record<string, number> = {};
  for (const { field, range } of SETTING_FIELDS) {
    if (!(field in v)) continue;
    const x = v[field];
    if (!Number.isFinite(x)) {
      errors.push({
        field,
        code: "E_TYPE",
        message: `${field}：请输入一个数字，允许范围 ${rangeText(range)}`,
        message_en: `${field}: enter a number, allowed range ${rangeText(range)}`,
      });
    } else if (!inRange(x, range)) {
      errors.push({
        field,
        code: "E_RANGE",
        message: `${field} = ${x} 超出允许范围 ${rangeText(range)}`,
        message_en: `${field} = ${x} is outside the allowed range ${rangeText(range)}`,
      });
    } else ok[field] = x;
  }
  // SPEC §2.12 cross-field rules, only on fields that passed their own check
  if ("gait.a1" in ok && "gait.a2" in ok && ok["gait.a1"] + ok["gait.a2"] >= 1 - TOL) {
    errors.push({
      field: "gait.a2",
      code: "E_TIMING",
      message: `a1 + a2 = ${ok["gait.a1"] + ok["gait.a2"]} 必须小于 1（矩形轨迹）`,
      message_en: `a1 + a2 = ${ok["gait.a1"] + ok["gait.a2"]} must be below 1 (rectangle trajectory)`,
    });
  }
  if ("dt_s" in ok) {
    const dt = ok.dt_s;
    // a phase the teacher leaves open keeps the student's value; the SPEC default is 10 s
    const phases = (["gait.T_su_s", "gait.T_sw_s"] as const).filter((f) => !(f in v) || f in ok);
    for (const f of phases) {
      const T = ok[f] ?? 10;
      const q = T / dt;
      if (Math.abs(q - Math.round(q)) > TOL) {
        errors.push({
          field: "dt_s",
          code: "E_TIMING",
          message: `Δt = ${dt} s 不能整除 ${f} = ${T} s`,
          message_en: `Δt = ${dt} s does not divide ${f} = ${T} s`,
        });
      }
    }
  }
  return errors;
}

/** The request body's settings: only the keys the teacher set, gait keys nested under `gait`. */
export function settingsBody(form: SettingsForm): ClassSettings {
  const v = parsedSettings(form);
  const out: ClassSettings = {};
  const gait: Record<string, number> = {};
  for (const [field, x] of Object.entries(v)) {
    if (field.startsWith("gait.")) gait[field.slice(5)] = x;
    else (out as Record<string, number>)[field] = x;
  }
  if (Object.keys(gait).length) out.gait = gait;
  return out;
}

// --- the results table ---------------------------------------------------------------------------

export interface ResultRow {
  id: string;
  name: string;
  number: string;
  /** Steps done (0 – 13) and the next step's id (null once all 13 are done). */
  stepsDone: number;
  nextStep: StepId | null;
  quiz: string;
  stability: string;
  grade: string;
  runs: number;
  graded: boolean;
  finished: boolean;
}

const N_STEPS = STEP_IDS.length; // 13

/** One row per attempt, in the service's order (creation time). */
export function resultRows(attempts: AttemptSummary[]): ResultRow[] {
  return attempts.map((a) => {
    const done = Math.min(Math.max(a.next_step - 1, 0), N_STEPS);
    return {
      id: a.attempt_id,
      name: a.student_name,
      number: a.student_number,
      stepsDone: done,
      nextStep: done < N_STEPS ? STEP_IDS[done] : null,
      quiz: `${a.quiz_points} / ${a.quiz_max}`,
      stability: a.stability_points === null ? "–" : `${fmt(a.stability_points)} / ${a.stability_max}`,
      grade: a.grade === null ? "–" : fmt(a.grade),
      runs: a.runs,
      graded: a.graded_run_id !== null,
      finished: a.status === "finished",
    };
  });
}

function fmt(x: number): string {
  return String(Number(x.toFixed(2)));
}

// --- tokens ---------------------------------------------------------------------------------------

const KEY = (code: string) => `quadlab.teacher_token.${code.trim().toUpperCase()}`;

export function saveToken(store: Pick<Storage, "setItem">, code: string, token: string): void {
  try {
    store.setItem(KEY(code), token);
  } catch {
    /* private mode or full storage: the teacher still has the token on screen */
  }
}

export function loadToken(store: Pick<Storage, "getItem">, code: string): string {
  try {
    return store.getItem(KEY(code)) ?? "";
  } catch {
    return "";
  }
}
