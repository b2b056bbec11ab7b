// Benchmark (issue 10 "Plots in binary"): time from clicking "next" on the kinematics step (the
// attempt's recorded run, POST /api/attempts/{id}/runs) to the first frame of the walk drawn after
// the step-9 screen is up, measured in the page (performance.now). Run once, not a test:
//   cd web && npm run build && npx playwright test -c benchmarks/playwright.config.ts
// Prints the median of N runs on the loopback and with the network throttled to 100 Mbit/s.
import { expect, test, type Page } from "@playwright/test";
import { answerAll, intro, LAYOUT_CENTRE, next, placeInstruments, title } from "../e2e/flow";

const N = Number(process.env.BENCH_RUNS ?? 7);

async function toKinematics(page: Page): Promise<void> {
  await intro(page, "计时", "bench");
  await next(page, 2);
  await next(page, 3);
  await next(page, 4);
  await placeInstruments(page, LAYOUT_CENTRE, 0);
  await next(page, 5);
  await next(page, 6);
  await next(page, 7);
  await answerAll(page);
  await next(page, 8);
  await answerAll(page);
}

/** One click → first frame, in ms (page clock). */
async function once(page: Page): Promise<number> {
  await page.evaluate(() => {
    const w = window as unknown as { __bench: { click?: number; frame?: number } };
    w.__bench = {};
    const btn = document.querySelector('[data-testid="btn-next"]');
    btn?.addEventListener("click", () => (w.__bench.click = performance.now()), { capture: true, once: true });
    const check = () => {
      const t = document.querySelector('[data-testid="step-title"]')?.textContent ?? "";
      const canvas = document.querySelector('[data-testid="walk-canvas"]') as HTMLCanvasElement | null;
      if (t.startsWith("9.") && canvas && canvas.width > 0) {
        // the frame after the one in which the walk screen appeared has been drawn
        requestAnimationFrame(() => requestAnimationFrame(() => (w.__bench.frame = performance.now())));
      } else requestAnimationFrame(check);
    };
    requestAnimationFrame(check);
  });
  await page.getByTestId("btn-next").click();
  await expect(title(page)).toHaveText(/^9\. /, { timeout: 60_000 });
  await page.waitForFunction(() => (window as unknown as { __bench: { frame?: number } }).__bench.frame !== undefined);
  const b = await page.evaluate(() => (window as unknown as { __bench: { click: number; frame: number } }).__bench);
  return b.frame - b.click;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

test("click on the run → first frame of the walk", async ({ page }) => {
  test.setTimeout(600_000);
  const sizes: number[] = [];
  page.on("response", async (r) => {
    if (r.url().includes("/runs") && r.request().method() === "POST") sizes.push((await r.body()).length);
  });
  await toKinematics(page);
  const cdp = await page.context().newCDPSession(page);
  const results: Record<string, number[]> = { loopback: [], "100 Mbit/s": [] };
  for (const [name, throughput] of [["loopback", -1], ["100 Mbit/s", 100e6 / 8]] as const) {
    await cdp.send("Network.enable");
    await cdp.send("Network.emulateNetworkConditions", {
      offline: false, latency: 0, downloadThroughput: throughput, uploadThroughput: throughput,
    });
    for (let i = 0; i < N; i++) {
      results[name].push(await once(page));
      await page.getByTestId("btn-back").click(); // back to step 8: the next click runs again
      await expect(title(page)).toHaveText(/^8\. /);
    }
  }
  const line = Object.entries(results)
    .map(([k, v]) => `${k}: median ${median(v).toFixed(0)} ms (${v.map((x) => x.toFixed(0)).join(", ")})`)
    .join("; ");
  console.log(`click → first frame, N = ${N}: ${line}; run response ${sizes.at(-1)} bytes`);
});
