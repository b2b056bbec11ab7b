// The teacher pages' model: the class settings form (SPEC §2.11 ranges and defaults) and the
// gradebook's query. Pure functions; the components only render them.
import { FIELDS, fieldOf, TOL, type InputField } from "../model/generated/fields";
import { REL_TOL } from "../model/generated/settings";
import { inRange, RANGES, rangeText, unitKey, type FieldError, type Range } from "../model/validate";

export type ClassSettings = { gait?: Record<string, number> } & Record<string, unknown>;

/** A setting a class may fix: its range (the one the form accepts) and SPEC's default (null: none). */
export interface SettingField {
  field: string;
  range: Range;
  specDefault: number | null;
}

/**
 * An input field a class may fix: the field table's range and default. A range relative to other
 * fields (H and h_max on the student's legs, SPEC §2.11) is its widest span over every allowed value
 * of those fields (the engine's `relative.span`); each student's run checks the exact range.
 */
function inputSetting(f: InputField): SettingField {
  const span = f.relative?.span;
  const range =
    RANGES[f.path] ??
    (span
      ? { lo: span[0], hi: span[1], loOpen: f.relative!.loOpen, hiOpen: f.relative!.hiOpen, unit: unitKey(f.unit) }
      : null);
  if (!range) throw new Error(`${f.path} is not an input field with a range`);
  return { field: f.path, range, specDefault: typeof f.default === "number" ? f.default : null };
}

/**
 * The settings a teacher may fix, in the field table's order: its teacher fields (T_s, a consistency
 * rule of T_su and T_sw, is not one), the Δt of graded runs after Δt (the service's, with Δt's
 * range) and the tolerance of numeric answers (the assessment's REL_TOL).
 */
export const SETTING_FIELDS: SettingField[] = FIELDS.filter(
  (f) => f.teacher && f.kind === "number" && !(f.relative && f.relative.lo === f.relative.hi),
)
  .flatMap((f) => {
    const s = inputSetting(f);
    return f.path === "dt_s" ? [s, { ...s, field: "graded_dt_s" }] : [s];
  })
  .concat({
    field: "rel_tol",
    range: {
      lo: REL_TOL.lo,
      hi: REL_TOL.hi,
      loOpen: REL_TOL.loOpen,
      hiOpen: REL_TOL.hiOpen,
      unit: unitKey(REL_TOL.unit),
    },
    specDefault: REL_TOL.default,
  });

/** The form: each setting's text as typed ("" = not set, the student's value or the default counts). */
export type SettingsForm = Record<string, string>;

export interface ClassForm {
  name: string;
  settings: SettingsForm;
}

export function emptyForm(): ClassForm {
  return { name: "", settings: Object.fromEntries(SETTING_FIELDS.map((f) => [f.field, ""])) };
}

/** The form of a class's saved settings (`{"gait": {"mu": 0.5}, "rel_tol": 0.005}` -> fields). */
export function settingsForm(settings: Record<string, unknown> | null | undefined): SettingsForm {
  const form: SettingsForm = Object.fromEntries(SETTING_FIELDS.map((f) => [f.field, ""]));
  const s = settings ?? {};
  for (const { field } of SETTING_FIELDS) {
    const v = field.startsWith("gait.") ? (s.gait as Record<string, unknown> | undefined)?.[field.slice(5)] : s[field];
    if (typeof v === "number") form[field] = String(v);
  }
  return form;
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
  return [...errors, ...validateSettings(form.settings)];
}

/** The errors of the settings alone (the class settings page). */
export function validateSettings(settings: SettingsForm): FieldError[] {
  const errors: FieldError[] = [];
  const v = parsedSettings(settings);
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
  for (const key of ["dt_s", "graded_dt_s"].filter((k) => k in ok)) {
    const dt = ok[key];
    // a phase the teacher leaves open keeps the student's value; the SPEC default is 10 s
    const phases = (["gait.T_su_s", "gait.T_sw_s"] as const).filter((f) => !(f in v) || f in ok);
    for (const f of phases) {
      const T = ok[f] ?? Number(fieldOf(f)?.default);
      const q = T / dt;
      if (Math.abs(q - Math.round(q)) > TOL) {
        errors.push({
          field: key,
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

// --- the gradebook --------------------------------------------------------------------------------

export const GRADEBOOK_SORTS = [
  "student_number",
  "name",
  "attempts",
  "grade",
  "quiz_points",
  "s_bar",
  "stability_points",
  "time_used_s",
  "status",
] as const;
export type GradebookSort = (typeof GRADEBOOK_SORTS)[number];
export const RUN_FILTERS = ["completed", "fell", "unreachable", "no_run", "not_started"] as const;

export interface GradebookQuery {
  sort: GradebookSort;
  order: "asc" | "desc";
  q: string;
  status: (typeof RUN_FILTERS)[number] | "";
  page: number;
  pageSize: number;
}

export const defaultGradebookQuery = (): GradebookQuery => ({
  sort: "student_number",
  order: "asc",
  q: "",
  status: "",
  page: 1,
  pageSize: 50,
});

/**
 * The query string of GET /api/classes/{code}/gradebook (the server sorts, filters and pages;
 * defaults are left out). An export carries the sort and filters but no page (it has every row).
 */
export function gradebookQuery(g: GradebookQuery, format: "json" | "csv" | "xlsx" = "json"): string {
  const p = new URLSearchParams();
  if (g.sort !== "student_number") p.set("sort", g.sort);
  if (g.order !== "asc") p.set("order", g.order);
  if (g.q.trim()) p.set("q", g.q.trim());
  if (g.status) p.set("status", g.status);
  if (format === "json") {
    if (g.page > 1) p.set("page", String(Math.floor(g.page)));
    if (g.pageSize !== 50) p.set("page_size", String(g.pageSize));
  } else p.set("format", format);
  return p.toString();
}

/** Clicking a column: the same column flips the order, another sorts ascending; back to page 1. */
export function sortBy(g: GradebookQuery, sort: GradebookSort): GradebookQuery {
  return { ...g, sort, order: g.sort === sort && g.order === "asc" ? "desc" : "asc", page: 1 };
}

export const pageCount = (total: number, pageSize: number): number => Math.max(1, Math.ceil(total / pageSize));
