// A small polyline plot of a time series (for the printable report and the PDF).

export interface PlotBox {
  x: number;
  y: number;
  w: number;
  h: number;
}

/**
 * Map the samples (t, v) into the box: t to the right, v up. Null samples split nothing and are
 * skipped. Returns the points and the value range used.
 */
export function plotPoints(t: readonly number[], v: readonly (number | null)[], box: PlotBox): { pts: [number, number][]; vmin: number; vmax: number } {
  const vals = v.filter((x): x is number => typeof x === "number" && Number.isFinite(x));
  if (!vals.length || !t.length) return { pts: [], vmin: 0, vmax: 0 };
  let vmin = Math.min(...vals, 0);
  let vmax = Math.max(...vals);
  if (vmax === vmin) vmax = vmin + 1;
  const t0 = t[0];
  const t1 = t[t.length - 1] === t0 ? t0 + 1 : t[t.length - 1];
  const pts: [number, number][] = [];
  t.forEach((ti, i) => {
    const vi = v[i];
    if (typeof vi !== "number" || !Number.isFinite(vi)) return;
    pts.push([box.x + ((ti - t0) / (t1 - t0)) * box.w, box.y + box.h - ((vi - vmin) / (vmax - vmin)) * box.h]);
  });
  return { pts, vmin, vmax };
}
