// The compact-view decoder against the message the Python encoder wrote (fixtures/, regenerated
// by `python scripts/columns_fixture.py`; tests/service/test_columns.py checks the same pair).
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { COLUMNS_MEDIA_TYPE, decodeColumns, readBody } from "./columns";

const here = (p: string) => fileURLToPath(new URL(p, import.meta.url));
const bytes = readFileSync(here("./fixtures/columns-lift-off.bin"));
const expected = JSON.parse(readFileSync(here("./fixtures/columns-lift-off.json"), "utf8"));
const buffer = () => bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;

describe("decodeColumns", () => {
  it("gives the JSON the Python decoder gives, nulls included", () => {
    const body = decodeColumns<typeof expected>(buffer());
    expect(body).toEqual(expected);
    const ts = body.timeseries as Record<string, unknown[]>;
    expect(ts.margin_mm.at(-1)).toBeNull(); // the lift-off sample (SPEC §4.15)
    expect(ts.zmp_mm.at(-1)).toBeNull();
    expect(Array.isArray(ts.foot_mm[0]) && Array.isArray((ts.foot_mm[0] as unknown[])[0])).toBe(true);
    expect(body.extensions.timeseries).toBeUndefined();
  });

  it("reads float32 values exactly as Math.fround of the float64 ones", () => {
    const body = decodeColumns<{ timeseries: Record<string, number[][]> }>(buffer());
    for (const row of body.timeseries.com_mm) for (const v of row) expect(Math.fround(v)).toBe(v);
    const t = (body.timeseries as unknown as Record<string, number[]>).t_s;
    expect(t[1]).toBe(0.1); // float64: times stay exact
  });

  it("refuses another format", () => {
    const bad = new Uint8Array(buffer().slice(0));
    bad[0] = 0x58;
    expect(() => decodeColumns(bad.buffer)).toThrow(/bad magic/);
    expect(() => decodeColumns(new ArrayBuffer(3))).toThrow(/too short/);
  });

  it("readBody picks the decoder by content type", () => {
    const compact = new Response(null, { headers: { "content-type": COLUMNS_MEDIA_TYPE } });
    expect(readBody(buffer(), compact)).toEqual(expected);
    const json = new Response(null, { headers: { "content-type": "application/json" } });
    const text = new TextEncoder().encode(JSON.stringify({ a: 1 }));
    expect(readBody(text.buffer as ArrayBuffer, json)).toEqual({ a: 1 });
  });
});
