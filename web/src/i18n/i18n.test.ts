import { describe, expect, it } from "vitest";
import en from "./en";
import zh from "./zh-CN";

function flatten(o: Record<string, unknown>, prefix = ""): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [k, v] of Object.entries(o)) {
    if (typeof v === "string") out[prefix + k] = v;
    else Object.assign(out, flatten(v as Record<string, unknown>, `${prefix}${k}.`));
  }
  return out;
}

describe("i18n", () => {
  const z = flatten(zh);
  const e = flatten(en);
  it("has every string in both languages", () => {
    expect(Object.keys(z).sort()).toEqual(Object.keys(e).sort());
    for (const [k, v] of Object.entries({ ...z, ...e })) expect(v.trim(), k).not.toBe("");
  });
  it("uses the same placeholders in both languages", () => {
    const ph = (s: string) => (s.match(/\{\w+\}/g) ?? []).sort();
    for (const k of Object.keys(z)) expect(ph(e[k]), k).toEqual(ph(z[k]));
  });
  it("writes the Chinese strings in Chinese", () => {
    const cjk = /[\u4e00-\u9fff]/;
    const chinese = Object.values(z).filter((s) => cjk.test(s)).length;
    expect(chinese / Object.keys(z).length).toBeGreaterThan(0.9);
  });
});

describe("merged messages", () => {
  it("keeps the app's keys and adds the walk panel's in both languages", async () => {
    const { messages } = await import("./index");
    const z = flatten(messages["zh-CN"] as Record<string, unknown>);
    const e = flatten(messages.en as Record<string, unknown>);
    expect(z["app.title"]).toBe(flatten(zh)["app.title"]);
    expect(Object.keys(z).some((k) => k.startsWith("walk."))).toBe(true);
    expect(Object.keys(z).sort()).toEqual(Object.keys(e).sort());
  });
});

describe("message syntax", () => {
  it("compiles every message of both languages (vue-i18n: '@', '|', braces are syntax)", async () => {
    const { makeI18n, messages } = await import("./index");
    const { vi } = await import("vitest");
    const err = vi.spyOn(console, "error").mockImplementation(() => {});
    const warn = vi.spyOn(console, "warn").mockImplementation(() => {});
    for (const locale of ["zh-CN", "en"] as const) {
      const i18n = makeI18n(locale);
      for (const key of Object.keys(flatten(messages[locale] as Record<string, unknown>))) {
        expect(() => i18n.global.t(key, { n: 1, name: "x", code: "C", username: "u", number: "1" }), key).not.toThrow();
      }
    }
    const problems = [...err.mock.calls, ...warn.mock.calls].map((c) => String(c[0]));
    err.mockRestore();
    warn.mockRestore();
    expect(problems).toEqual([]);
  });
});
