// Fails when src/model/generated/openapi.d.ts is stale relative to openapi.json (run `npm run gen:api`).
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
// @ts-expect-error: a plain ES module script without type declarations
import { generate } from "../../scripts/gen-api.mjs";

const here = (p: string) => fileURLToPath(new URL(p, import.meta.url));

describe("generated API types", () => {
  it("model/generated/openapi.d.ts matches openapi.json", async () => {
    const spec = JSON.parse(readFileSync(here("../../openapi.json"), "utf8"));
    const committed = readFileSync(here("../model/generated/openapi.d.ts"), "utf8").replace(/\r\n/g, "\n");
    expect(committed).toBe(await generate(spec));
  }, 30000);

  it("covers the endpoints the front end calls", () => {
    const spec = JSON.parse(readFileSync(here("../../openapi.json"), "utf8"));
    for (const p of [
      "/api/simulations",
      "/api/attempts",
      "/api/attempts/{attempt_id}/steps/{number}",
      "/api/attempts/{attempt_id}/runs",
      "/api/attempts/{attempt_id}/questions",
      "/api/attempts/{attempt_id}/questions/{question_id}/answer",
      "/api/attempts/{attempt_id}/finish",
      "/api/designs",
      "/api/designs/{code}",
    ])
      expect(spec.paths, p).toHaveProperty([p]);
  });
});
