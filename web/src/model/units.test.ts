import { describe, expect, it } from "vitest";
import { degToRad, formatQuantity, radToDeg, unitLabel, unitOfKey } from "./units";

describe("units", () => {
  it("reads the unit from a SPEC §6 key suffix", () => {
    expect(unitOfKey("length_mm")).toBe("mm");
    expect(unitOfKey("com_acc_mm_s2")).toBe("mm_s2");
    expect(unitOfKey("leg_section_area_mm2")).toBe("mm2");
    expect(unitOfKey("joint_torque_Nm")).toBe("Nm");
    expect(unitOfKey("contact_force_B_N")).toBe("N");
    expect(unitOfKey("gravity_mps2")).toBe("mps2");
    expect(unitOfKey("t_s")).toBe("s");
    expect(unitOfKey("k_T")).toBe("none");
  });
  it("formats with the label", () => {
    expect(formatQuantity(1.234, "Nm")).toBe("1.23 N·m");
    expect(formatQuantity(45, "deg", 0)).toBe("45°");
    expect(formatQuantity(null, "mm")).toBe("—");
    expect(unitLabel("mm2")).toBe("mm²");
  });
  it("converts degrees both ways", () => {
    expect(degToRad(180)).toBeCloseTo(Math.PI, 15);
    expect(radToDeg(degToRad(37.5))).toBeCloseTo(37.5, 12);
  });
});
