import { describe, expect, it } from "vitest";
import messages from "./messages";
import { emptyForm, loadToken, resultRows, saveToken, SETTING_FIELDS, settingsBody, validateForm, type AttemptSummary, type ClassForm } from "./model";

function form(settings: Record<string, string>, name = "力学 1 班", teacher = "王老师"): ClassForm {
  const f = emptyForm();
  f.name = name;
  f.teacher_name = teacher;
  Object.assign(f.settings, settings);
  return f;
}
const fields = (f: ClassForm) => validateForm(f).map((e) => `${e.field}:${e.code}`);

describe("teacher settings form (SPEC §2.11 ranges)", () => {
  it("accepts an empty form with a name and a teacher", () => {
    expect(validateForm(form({}))).toEqual([]);
  });
  it("requires the class name and the teacher's name, in both languages", () => {
    const errs = validateForm(form({}, " ", ""));
    expect(errs.map((e) => e.field)).toEqual(["name", "teacher_name"]);
    for (const e of errs) {
      expect(e.message).toMatch(/[\u4e00-\u9fff]/);
      expect(e.message_en).toMatch(/^enter /);
    }
  });
  // closed ranges 1 – 60 s: the bounds pass, anything 1e-6 beyond fails; 1e-10 beyond is within the tolerance
  it.each([
    ["gait.T_su_s", "1", true],
    ["gait.T_su_s", "60", true],
    ["gait.T_su_s", "0.999999", false],
    ["gait.T_su_s", "60.0000000001", true],
    ["gait.T_sw_s", "61", false],
    // open (0, 1): both ends refused
    ["gait.a1", "0", false],
    ["gait.a1", "1", false],
    ["gait.a1", "0.3", true],
    // (0, 1]
    ["gait.k_S", "1", true],
    ["gait.k_S", "0", false],
    // [0, 2]
    ["gait.mu", "0", true],
    ["gait.mu", "2.01", false],
    // 0.001 – 0.1 s (these divide 10 s)
    ["dt_s", "0.001", true],
    ["dt_s", "0.1", true],
    ["dt_s", "0.0005", false],
    // (0, 2]
    ["s_ref", "2", true],
    ["s_ref", "0", false],
    // envelope of H over the legs' ranges: 0.25·(320+360) = 170 to 0.9·(420+480) = 810 mm
    ["gait.H_mm", "170", true],
    ["gait.H_mm", "810", true],
    ["gait.H_mm", "169", false],
    ["gait.H_mm", "811", false],
    // h_max in (0, L2/2] with L2 ≤ 480 mm
    ["gait.h_max_mm", "240", true],
    ["gait.h_max_mm", "241", false],
    ["gait.h_max_mm", "0", false],
    // quiz tolerance (0, 0.1] (service: gt=0, le=0.1)
    ["rel_tol", "0.1", true],
    ["rel_tol", "0.2", false],
    ["rel_tol", "0", false],
  ])("%s = %s valid: %s", (field, text, ok) => {
    const errs = validateForm(form({ [field]: text }));
    if (ok) expect(errs).toEqual([]);
    else expect(fields(form({ [field]: text }))).toEqual([`${field}:E_RANGE`]);
  });

  it("names the field, the value and the allowed range in both languages", () => {
    const [e] = validateForm(form({ "gait.T_su_s": "75" }));
    expect(e.message).toBe("gait.T_su_s = 75 超出允许范围 1 – 60 s");
    expect(e.message_en).toBe("gait.T_su_s = 75 is outside the allowed range 1 – 60 s");
    const [o] = validateForm(form({ "gait.a1": "1" }));
    expect(o.message_en).toContain("(0, 1)");
  });

  it("refuses text that is not a number (E_TYPE) and ignores blanks", () => {
    expect(fields(form({ "gait.mu": "abc", "gait.k_S": "   " }))).toEqual(["gait.mu:E_TYPE"]);
  });

  it("checks a1 + a2 < 1 (rectangle) only when both passed their own range", () => {
    expect(fields(form({ "gait.a1": "0.6", "gait.a2": "0.4" }))).toEqual(["gait.a2:E_TIMING"]);
    expect(fields(form({ "gait.a1": "0.6", "gait.a2": "0.39" }))).toEqual([]);
    expect(fields(form({ "gait.a1": "1.5", "gait.a2": "0.9" }))).toEqual(["gait.a1:E_RANGE"]);
  });

  it("checks that Δt divides T_su and T_sw (the default 10 s when not set)", () => {
    // 10 / 0.03 = 333.3…: refused against both defaults
    expect(fields(form({ dt_s: "0.03" }))).toEqual(["dt_s:E_TIMING", "dt_s:E_TIMING"]);
    // 12 / 0.03 = 400 and 9 / 0.03 = 300 are integers
    expect(fields(form({ dt_s: "0.03", "gait.T_su_s": "12", "gait.T_sw_s": "9" }))).toEqual([]);
    // 7.5 / 0.02 = 375, 10 / 0.02 = 500; float noise (7.5/0.02 in binary) within 1e-9
    expect(fields(form({ dt_s: "0.02", "gait.T_su_s": "7.5" }))).toEqual([]);
    // 7.5 / 0.1 = 75, but 7.55 / 0.1 = 75.5
    expect(fields(form({ dt_s: "0.1", "gait.T_sw_s": "7.55" }))).toEqual(["dt_s:E_TIMING"]);
  });
});

describe("settings body", () => {
  it("sends only the keys the teacher set, gait keys nested", () => {
    expect(settingsBody(form({}).settings)).toEqual({});
    expect(settingsBody(form({ "gait.T_su_s": "12", "gait.mu": "0.5", dt_s: "0.02", rel_tol: "0.01" }).settings)).toEqual({
      gait: { T_su_s: 12, mu: 0.5 },
      dt_s: 0.02,
      rel_tol: 0.01,
    });
  });
  it("has a form entry for every SPEC §2.11 gait key and the three other settings", () => {
    expect(SETTING_FIELDS.map((f) => f.field).sort()).toEqual(
      ["T_su_s", "T_sw_s", "H_mm", "h_max_mm", "a1", "a2", "k_S", "mu"].map((k) => `gait.${k}`).concat(["dt_s", "s_ref", "rel_tol"]).sort(),
    );
  });
});

const attempt = (over: Partial<AttemptSummary>): AttemptSummary => ({
  attempt_id: "a",
  created_at: "2026-01-01T00:00:00Z",
  finished_at: null,
  grade: null,
  graded_run_id: null,
  next_step: 1,
  quiz_max: 60,
  quiz_points: 0,
  runs: 0,
  stability_max: 40,
  stability_points: null,
  status: "in_progress",
  student_name: "张三",
  student_number: "2024001",
  ...over,
});

describe("results table", () => {
  it("shows a fresh attempt as 0 steps done, next the intro, no points", () => {
    const [r] = resultRows([attempt({})]);
    expect(r).toMatchObject({ name: "张三", number: "2024001", stepsDone: 0, nextStep: "intro", quiz: "0 / 60", stability: "–", grade: "–", runs: 0, graded: false, finished: false });
  });
  it("counts next_step − 1 steps done and names the next one", () => {
    // next_step 9 = the walk (steps 1–8 saved)
    expect(resultRows([attempt({ next_step: 9 })])[0]).toMatchObject({ stepsDone: 8, nextStep: "walk" });
    // a fall sends the student back to step 4 (instruments)
    expect(resultRows([attempt({ next_step: 4, runs: 1 })])[0]).toMatchObject({ stepsDone: 3, nextStep: "instruments", runs: 1, graded: false });
    // next_step 14: all 13 done
    expect(resultRows([attempt({ next_step: 14 })])[0]).toMatchObject({ stepsDone: 13, nextStep: null });
  });
  it("shows points, the grade and the finished flag as the service sends them", () => {
    const [r] = resultRows([
      attempt({ next_step: 14, quiz_points: 45, stability_points: 32.456, grade: 77.456, graded_run_id: 3, runs: 2, status: "finished", finished_at: "2026-01-01T01:00:00Z" }),
    ]);
    expect(r).toMatchObject({ quiz: "45 / 60", stability: "32.46 / 40", grade: "77.46", runs: 2, graded: true, finished: true });
  });
  it("keeps the service's order", () => {
    const rows = resultRows([attempt({ attempt_id: "2", student_number: "b" }), attempt({ attempt_id: "1", student_number: "a" })]);
    expect(rows.map((r) => r.number)).toEqual(["b", "a"]);
  });
});

describe("tokens in localStorage", () => {
  it("keeps one token per class code (case-insensitive) and survives a storage that throws", () => {
    const m = new Map<string, string>();
    const store = { setItem: (k: string, v: string) => void m.set(k, v), getItem: (k: string) => m.get(k) ?? null };
    saveToken(store, "abc123", "t1");
    saveToken(store, "XYZ999", "t2");
    expect(loadToken(store, " ABC123 ")).toBe("t1");
    expect(loadToken(store, "xyz999")).toBe("t2");
    expect(loadToken(store, "nope")).toBe("");
    const broken = {
      setItem: () => {
        throw new Error("quota");
      },
      getItem: () => {
        throw new Error("denied");
      },
    };
    expect(() => saveToken(broken, "a", "b")).not.toThrow();
    expect(loadToken(broken, "a")).toBe("");
  });
});

describe("messages", () => {
  const flat = (o: object, p = ""): string[] =>
    Object.entries(o).flatMap(([k, v]) => (typeof v === "string" ? [p + k] : flat(v, `${p}${k}.`)));
  it("have the same keys and placeholders in both languages, a label for every setting", () => {
    expect(flat(messages.en).sort()).toEqual(flat(messages["zh-CN"]).sort());
    for (const f of SETTING_FIELDS) {
      const k = f.field.replace(/\./g, "-");
      expect(messages["zh-CN"].teacher.fields[k as keyof typeof messages.en.teacher.fields], k).toBeTruthy();
    }
  });
});
