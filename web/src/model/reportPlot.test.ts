import { describe, expect, it } from "vitest";
import { plotPoints } from "./reportPlot";

describe("report plot", () => {
  it("maps the corners of the data onto the corners of the box", () => {
    const { pts, vmin, vmax } = plotPoints([0, 40, 80], [0, 50, 100], { x: 10, y: 20, w: 200, h: 100 });
    expect(vmin).toBe(0);
    expect(vmax).toBe(100);
    expect(pts).toEqual([[10, 120], [110, 70], [210, 20]]);
  });
  it("includes zero in the value range and skips nulls", () => {
    const { pts, vmin } = plotPoints([0, 1, 2], [5, null, 10], { x: 0, y: 0, w: 2, h: 10 });
    expect(vmin).toBe(0);
    expect(pts).toEqual([[0, 5], [2, 0]]);
  });
});
