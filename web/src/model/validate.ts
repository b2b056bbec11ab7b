// Live validation of the input document as it is typed (SPEC §2 ranges, §2.12 codes). The
// ranges, the boundary tolerance and which fields each step owns are the engine's field table
// (model/generated/fields.ts). The server validates again; its errors are shown by field the same way.
import { INSTRUMENTS, SECTION_PARAMS, type InstrumentKey } from "./catalog";
import type { InputDocument } from "./document";
import { fieldOf, FIELDS, TOL } from "./generated/fields";
import type { components } from "./generated/openapi";
import { DESIGN_STEP_IDS } from "./generated/steps";
import { UNITS, type UnitKey } from "./units";

export interface Range {
  lo: number;
  hi: number;
  loOpen?: boolean;
  hiOpen?: boolean;
  unit: UnitKey;
}

/** An error of one field, as the service's (OpenAPI's `ApiErrorItem`): code, dotted field, zh-CN and English. */
export type FieldError = components["schemas"]["ApiErrorItem"];

/** "600 – 1200 mm" for a closed range, "(0, 1)" or "(0, 210] mm" with open ends. */
export function rangeText(r: Range, digits = 6): string {
  const f = (v: number) => String(Number(v.toFixed(digits)));
  const u = UNITS[r.unit] ? ` ${UNITS[r.unit]}` : "";
  if (!r.loOpen && !r.hiOpen) return `${f(r.lo)} – ${f(r.hi)}${u}`;
  return `${r.loOpen ? "(" : "["}${f(r.lo)}, ${f(r.hi)}${r.hiOpen ? ")" : "]"}${u}`;
}

export function inRange(v: number, r: Range): boolean {
  const okLo = r.loOpen ? v > r.lo + TOL : v >= r.lo - TOL;
  const okHi = r.hiOpen ? v < r.hi - TOL : v <= r.hi + TOL;
  return okLo && okHi;
}

/** The unit key of a field table unit ("mm", "deg", "m/s²", "s", "" …). */
export function unitKey(unit: string): UnitKey {
  if (unit === "") return "none";
  if (unit === "m/s²") return "mps2";
  if (unit in UNITS) return unit as UnitKey;
  throw new Error(`no unit key for the field table's unit ${unit}`);
}

const SUBSCRIPT = "₀₁₂₃₄₅₆₇₈₉";

/**
 * A field's label on screen: the field table's, in the language asked (English capitalised), with a
 * symbol's digit as a subscript ("大腿长度 L1" -> "大腿长度 L₁", "outer width a1" -> "Outer width a₁").
 */
export function fieldLabel(path: string, lang: string): string {
  const f = fieldOf(path);
  if (!f) return path;
  const text = lang === "en" ? f.en.charAt(0).toUpperCase() + f.en.slice(1) : f.zh;
  return text.replace(/\b([A-Za-z])(\d)\b/g, (_, c: string, d: string) => c + SUBSCRIPT[+d]);
}

/** A field's unit key (the field table's unit). */
export function fieldUnit(path: string): UnitKey {
  return unitKey(fieldOf(path)?.unit ?? "");
}

const fieldRange = (f: (typeof FIELDS)[number]): Range | null =>
  f.lo === null || f.hi === null
    ? null
    : { lo: f.lo, hi: f.hi, loOpen: f.loOpen, hiOpen: f.hiOpen, unit: unitKey(f.unit) };

/** Static ranges of SPEC §2.4–§2.11 by dotted field (section parameters included). */
export const RANGES: Record<string, Range> = Object.fromEntries(
  FIELDS.flatMap((f) => {
    const r = fieldRange(f);
    return r ? [[f.path, r]] : [];
  }),
);

/** Inner section parameters and the outer one each must stay below (SPEC §2.5). */
const INNER_OF: Record<string, string> = Object.fromEntries(
  FIELDS.flatMap((f) => (f.innerOf ? [[f.path.slice("legs.section.".length), f.innerOf]] : [])),
);

/**
 * The range of a field relative to others (the field table's `relative`: factors lo, hi of the sum of
 * the fields `of`), for the given values of those fields.
 */
export function relativeRange(field: string, values: (path: string) => number): Range | null {
  const f = fieldOf(field);
  const rel = f?.relative;
  if (!f || !rel) return null;
  const sum = rel.of.reduce((s, p) => s + values(p), 0);
  return { lo: rel.lo * sum, hi: rel.hi * sum, loOpen: rel.loOpen, hiOpen: rel.hiOpen, unit: unitKey(f.unit) };
}

/** The range of any field, those that depend on other fields (H and h_max on the legs) included. */
export function rangeOf(field: string, doc: InputDocument): Range | null {
  return RANGES[field] ?? relativeRange(field, (p) => Number(get(doc, p)));
}

function rangeError(field: string, value: unknown, r: Range): FieldError | null {
  if (typeof value !== "number" || !Number.isFinite(value)) {
    return {
      field,
      code: "E_TYPE",
      message: `${field}：请输入一个数字，允许范围 ${rangeText(r)}`,
      message_en: `${field}: enter a number, allowed range ${rangeText(r)}`,
    };
  }
  if (inRange(value, r)) return null;
  return {
    field,
    code: "E_RANGE",
    message: `${field} = ${value} 超出允许范围 ${rangeText(r)}`,
    message_en: `${field} = ${value} is outside the allowed range ${rangeText(r)}`,
  };
}

function get(doc: InputDocument, field: string): unknown {
  let cur: unknown = doc;
  for (const part of field.split(".")) {
    if (cur === null || typeof cur !== "object") return undefined;
    cur = (cur as Record<string, unknown>)[part];
  }
  return cur;
}

/** All errors of the document, in the field order of SPEC §2.1. */
export function validateDocument(doc: InputDocument): FieldError[] {
  const errors: FieldError[] = [];
  const push = (e: FieldError | null) => {
    if (e) errors.push(e);
  };
  for (const f of ["frame.length_mm", "frame.width_mm"]) push(rangeError(f, get(doc, f), RANGES[f]));

  // SPEC §2.5 section parameters, then inner < outer
  const sec = doc.legs.section;
  const params = SECTION_PARAMS[sec.type];
  if (!params) {
    push({
      field: "legs.section.type",
      code: "E_SECTION_TYPE",
      message: `未知的截面类型 ${String(sec.type)}`,
      message_en: `unknown section type ${String(sec.type)}`,
    });
  } else {
    let allOk = true;
    for (const [p] of params) {
      const field = `legs.section.${p}`;
      const e = rangeError(field, sec[p], rangeOf(field, doc)!);
      if (e) allOk = false;
      push(e);
    }
    if (allOk) {
      for (const [p] of params) {
        const outer = INNER_OF[p];
        if (outer && (sec[p] as number) >= (sec[outer] as number)) {
          push({
            field: `legs.section.${p}`,
            code: "E_SECTION_INNER",
            message: `内尺寸 ${p} = ${sec[p]} mm 必须小于外尺寸 ${outer} = ${sec[outer]} mm`,
            message_en: `inner ${p} = ${sec[p]} mm must be smaller than outer ${outer} = ${sec[outer]} mm`,
          });
        }
      }
    }
  }
  const legOk = [
    rangeError("legs.L1_mm", doc.legs.L1_mm, RANGES["legs.L1_mm"]),
    rangeError("legs.L2_mm", doc.legs.L2_mm, RANGES["legs.L2_mm"]),
  ];
  legOk.forEach(push);
  push(rangeError("slope_deg", doc.slope_deg, RANGES.slope_deg));

  // SPEC §2.8 layout
  const seen = new Map<InstrumentKey, string>();
  for (const cell of Object.keys(doc.layout).sort()) {
    const key = doc.layout[cell];
    if (!/^[1-9]$/.test(cell)) {
      push({
        field: `layout.${cell}`,
        code: "E_LAYOUT_CELL",
        message: `格子编号 ${cell} 无效（1–9）`,
        message_en: `invalid cell ${cell} (1–9)`,
      });
      continue;
    }
    if (!(key in INSTRUMENTS)) {
      push({
        field: `layout.${cell}`,
        code: "E_INSTRUMENT",
        message: `未知仪器 ${key}`,
        message_en: `unknown instrument ${key}`,
      });
      continue;
    }
    if (seen.has(key)) {
      push({
        field: `layout.${cell}`,
        code: "E_LAYOUT_DUPLICATE",
        message: `${INSTRUMENTS[key].zh} 已放在格子 ${seen.get(key)}，每台仪器只能放一次`,
        message_en: `the ${INSTRUMENTS[key].en} is already in cell ${seen.get(key)}; each instrument is placed once`,
      });
    } else seen.set(key, cell);
  }
  if (seen.size < 3) {
    push({
      field: "layout",
      code: "E_LAYOUT_COUNT",
      message: `至少放置 3 台不同的仪器（现在 ${seen.size} 台）`,
      message_en: `place at least 3 different instruments (now ${seen.size})`,
    });
  }

  if (doc.gravity.environment === "custom") {
    const e = rangeError("gravity.g_mps2", doc.gravity.g_mps2, RANGES["gravity.g_mps2"]);
    if (e) push({ ...e, code: "E_GRAVITY" });
  }

  // SPEC §2.11 gait
  const g = doc.gait;
  const tsu = rangeError("gait.T_su_s", g.T_su_s, RANGES["gait.T_su_s"]);
  const tsw = rangeError("gait.T_sw_s", g.T_sw_s, RANGES["gait.T_sw_s"]);
  push(tsu);
  push(tsw);
  const legsValid = !legOk[0] && !legOk[1];
  if (g.H_mm !== null && legsValid) push(rangeError("gait.H_mm", g.H_mm, rangeOf("gait.H_mm", doc)!));
  if (g.h_max_mm !== null && legsValid) push(rangeError("gait.h_max_mm", g.h_max_mm, rangeOf("gait.h_max_mm", doc)!));
  const a1 = rangeError("gait.a1", g.a1, RANGES["gait.a1"]);
  const a2 = rangeError("gait.a2", g.a2, RANGES["gait.a2"]);
  push(a1);
  push(a2);
  if (!a1 && !a2 && doc.swing_trajectory === "rectangle" && g.a1 + g.a2 >= 1 - TOL) {
    push({
      field: "gait.a2",
      code: "E_TIMING",
      message: `矩形轨迹要求 a1 + a2 < 1（现在 ${g.a1 + g.a2}）`,
      message_en: `a rectangle needs a1 + a2 < 1 (now ${g.a1 + g.a2})`,
    });
  }
  push(rangeError("gait.k_S", g.k_S, RANGES["gait.k_S"]));
  push(rangeError("gait.mu", g.mu, RANGES["gait.mu"]));
  const dt = rangeError("dt_s", doc.dt_s, RANGES.dt_s);
  push(dt);
  if (!dt && !tsu && !tsw) {
    const divides = (T: number) => Math.abs(T / doc.dt_s - Math.round(T / doc.dt_s)) <= TOL;
    if (!divides(g.T_su_s) || !divides(g.T_sw_s)) {
      push({
        field: "dt_s",
        code: "E_TIMING",
        message: `Δt = ${doc.dt_s} s 必须整除 T_su 和 T_sw`,
        message_en: `Δt = ${doc.dt_s} s must divide T_su and T_sw`,
      });
    }
  }
  push(rangeError("s_ref", doc.s_ref, RANGES.s_ref));
  if (!Number.isInteger(doc.timeseries_stride) || doc.timeseries_stride < 1) {
    push({
      field: "timeseries_stride",
      code: "E_RANGE",
      message: "timeseries_stride 必须是 ≥ 1 的整数",
      message_en: "timeseries_stride must be an integer ≥ 1",
    });
  }
  return errors;
}

/** Errors grouped by field (first one per field shown next to it). */
export function errorsByField(errors: readonly FieldError[]): Record<string, FieldError[]> {
  const out: Record<string, FieldError[]> = {};
  for (const e of errors) (out[e.field] ??= []).push(e);
  return out;
}

/** Which fields each input step owns (an error there blocks that step): the field table's owning step. */
export const STEP_FIELDS: Record<string, (f: string) => boolean> = Object.fromEntries(
  DESIGN_STEP_IDS.map((step) => [step, (f: string) => fieldOf(f)?.stepId === step]),
);
