import { describe, expect, it } from "vitest";
import { quintic, swingOffset, swingPath } from "./trajectory";

describe("quintic blend (SPEC §4.7)", () => {
  it("has the end values and the identities of the spec", () => {
    expect(quintic(0)).toBe(0);
    expect(quintic(1)).toBe(1);
    expect(quintic(0.5)).toBeCloseTo(0.5, 12);
    expect(quintic(-1)).toBe(0);
    expect(quintic(2)).toBe(1);
    // q' = 30 τ²(1−τ)² by central differences
    for (const t of [0.1, 0.3, 0.77]) {
      const h = 1e-6;
      expect((quintic(t + h) - quintic(t - h)) / (2 * h)).toBeCloseTo(30 * t * t * (1 - t) ** 2, 6);
    }
  });
});

describe("swing shapes (SPEC §4.9)", () => {
  const S = 400;
  const h = 105;
  for (const shape of ["rectangle", "triangle", "ellipse"] as const) {
    it(`${shape} starts at 0, ends at S and stays above the slope`, () => {
      const p = swingPath(shape, S, h, 0.5, 0.25, 200);
      expect(p[0][0]).toBeCloseTo(0, 12);
      expect(p[0][1]).toBeCloseTo(0, 12);
      expect(p[200][0]).toBeCloseTo(S, 9);
      expect(p[200][1]).toBeCloseTo(0, 9);
      expect(Math.min(...p.map((q) => q[1]))).toBeGreaterThanOrEqual(-1e-12);
      expect(Math.max(...p.map((q) => q[1]))).toBeCloseTo(h, 6);
    });
  }
  it("rectangle holds x = 0 while lifting and z = h while moving forward", () => {
    expect(swingOffset("rectangle", 0.25, S, h, 0.5, 0.25)).toEqual([0, h * 0.5]);
    expect(swingOffset("rectangle", 0.625, S, h, 0.5, 0.25)).toEqual([S * 0.5, h]);
  });
  it("ellipse is the half-ellipse centred on (S/2, 0) (SPEC §4.9 erratum)", () => {
    for (const u of [0.1, 0.4, 0.8]) {
      const [x, z] = swingOffset("ellipse", u, S, h, 0.5, 0.25);
      expect(((x - S / 2) / (S / 2)) ** 2 + (z / h) ** 2).toBeCloseTo(1, 12);
    }
  });
  it("triangle apex is at (S/2, h) at τ = a1 T_sw", () => {
    const [x, z] = swingOffset("triangle", 0.5, S, h, 0.5, 0.25);
    expect(x).toBeCloseTo(S / 2, 12);
    expect(z).toBeCloseTo(h, 12);
  });
});
