import { describe, expect, it } from "vitest";
import { parseNumberText } from "./numberText";

describe("parseNumberText", () => {
  it("reads plain decimals, with a point or a decimal comma", () => {
    expect(parseNumberText("12")).toBe(12);
    expect(parseNumberText(" 10.5 ")).toBe(10.5);
    expect(parseNumberText("10,5")).toBe(10.5);
    expect(parseNumberText("-3")).toBe(-3);
    expect(parseNumberText(".5")).toBe(0.5);
    expect(parseNumberText("7.")).toBe(7);
  });
  it("refuses what is not a plain number instead of changing it", () => {
    for (const t of ["12abc", "abc", "1e1", "1.2.3", "10,5,1", "--5", "0x10", "Infinity", "1 000"]) {
      expect(Number.isNaN(parseNumberText(t) as number), t).toBe(true);
    }
  });
  it("an empty field is no number", () => {
    expect(parseNumberText("")).toBeNull();
    expect(parseNumberText("   ")).toBeNull();
  });
});
