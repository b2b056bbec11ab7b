import { describe, expect, it } from "vitest";
import { defaultDocument } from "./document";
import { errorsByField, fieldLabel, fieldUnit, inRange, rangeOf, rangeText, validateDocument } from "./validate";

function valid() {
  const d = defaultDocument();
  d.layout = { "2": "robotic_arm", "5": "radio_antenna", "8": "solar_panel" };
  return d;
}
const codes = (d: ReturnType<typeof valid>) => validateDocument(d).map((e) => `${e.code}@${e.field}`);

describe("validation (SPEC §2.12)", () => {
  it("accepts the defaults with three instruments", () => {
    expect(validateDocument(valid())).toEqual([]);
  });

  it("needs at least three distinct instruments", () => {
    const d = valid();
    d.layout = { "1": "camera", "2": "camera" };
    expect(codes(d)).toEqual(["E_LAYOUT_DUPLICATE@layout.2", "E_LAYOUT_COUNT@layout"]);
    d.layout = {};
    expect(codes(d)).toEqual(["E_LAYOUT_COUNT@layout"]);
  });

  it("reports a range error with the range in both languages", () => {
    const d = valid();
    d.frame.length_mm = 1300;
    const [e] = validateDocument(d);
    expect(e.code).toBe("E_RANGE");
    expect(e.field).toBe("frame.length_mm");
    expect(e.message).toContain("600 – 1200 mm");
    expect(e.message_en).toContain("600 – 1200 mm");
    expect(e.message).toMatch(/[\u4e00-\u9fff]/);
  });

  it("accepts closed bounds within 1e-9 and rejects open bounds", () => {
    const d = valid();
    d.frame.length_mm = 1200 + 5e-10;
    d.slope_deg = 30;
    d.gait.k_S = 1;
    expect(validateDocument(d)).toEqual([]);
    d.gait.a1 = 0;
    expect(codes(d)).toEqual(["E_RANGE@gait.a1"]);
  });

  it("derives H and h_max ranges from L1 and L2", () => {
    const d = valid();
    expect(rangeOf("gait.H_mm", d)).toMatchObject({ lo: 200, hi: 720 });
    d.gait.H_mm = 199;
    d.gait.h_max_mm = 210.5;
    expect(codes(d)).toEqual(["E_RANGE@gait.H_mm", "E_RANGE@gait.h_max_mm"]);
    expect(rangeText(rangeOf("gait.h_max_mm", d)!)).toBe("(0, 210] mm");
  });

  it("checks inner < outer and type errors of sections", () => {
    const d = valid();
    d.legs.section = { type: "circ_hollow", D1_mm: 40, D2_mm: 40 };
    expect(codes(d)).toEqual(["E_SECTION_INNER@legs.section.D2_mm"]);
    d.legs.section = { type: "rect_solid", a_mm: Number.NaN, b_mm: 40 };
    expect(codes(d)).toEqual(["E_TYPE@legs.section.a_mm"]);
  });

  it("applies the cross-field timing rules", () => {
    const d = valid();
    d.gait.a1 = 0.6;
    d.gait.a2 = 0.4;
    expect(codes(d)).toEqual(["E_TIMING@gait.a2"]);
    d.swing_trajectory = "ellipse";
    expect(codes(d)).toEqual([]);
    d.dt_s = 0.03;
    expect(codes(d)).toEqual(["E_TIMING@dt_s"]);
  });

  it("checks a custom g", () => {
    const d = valid();
    d.gravity = { environment: "custom", g_mps2: 25 };
    expect(codes(d)).toEqual(["E_GRAVITY@gravity.g_mps2"]);
    d.gravity.g_mps2 = 0.1;
    expect(codes(d)).toEqual([]);
  });

  it("groups errors by field", () => {
    const d = valid();
    d.frame.width_mm = 100;
    d.legs.L1_mm = 1000;
    expect(Object.keys(errorsByField(validateDocument(d)))).toEqual(["frame.width_mm", "legs.L1_mm"]);
    expect(inRange(0.5, { lo: 0, hi: 1, loOpen: true, hiOpen: true, unit: "none" })).toBe(true);
  });
});

describe("a field's label and unit on screen (the field table's)", () => {
  it("typesets a symbol's digit as a subscript and capitalises English", () => {
    expect(fieldLabel("legs.L1_mm", "zh-CN")).toBe("大腿长度 L₁");
    expect(fieldLabel("legs.L1_mm", "en")).toBe("Thigh length L₁");
    expect(fieldLabel("legs.section.a1_mm", "en")).toBe("Outer width a₁");
    expect(fieldLabel("frame.length_mm", "zh-CN")).toBe("机架长度 l");
    expect(fieldLabel("slope_deg", "en")).toBe("Slope angle θ");
  });

  it("maps the table's units to the screen's unit keys", () => {
    expect(fieldUnit("frame.length_mm")).toBe("mm");
    expect(fieldUnit("slope_deg")).toBe("deg");
    expect(fieldUnit("gravity.g_mps2")).toBe("mps2");
    expect(fieldUnit("gait.a1")).toBe("none");
  });
});
