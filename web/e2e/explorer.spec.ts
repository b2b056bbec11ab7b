// The design explorer in the browser (issue 10): hidden before the attempt is finished (the server
// refuses it), then the student's rank, the best layouts on the grid and the plots.
import { expect, test } from "@playwright/test";
import { answerAll, intro, LAYOUT_CENTRE, next, numbersIn, placeInstruments, Shots, title } from "./flow";

test("after finishing, a student sees where the layout ranks among all layouts", async ({ page, request }) => {
  const shots = new Shots(page, "explorer-");
  const attempt = { id: "", token: "" };
  page.on("response", async (res) => {
    if (new URL(res.url()).pathname === "/api/attempts" && res.status() === 201) {
      const body = await res.json();
      attempt.id = body.attempt_id;
      attempt.token = body.attempt_token;
    }
  });
  await intro(page, "王五", "20260099");
  for (const n of [2, 3, 4]) await next(page, n);
  await placeInstruments(page, LAYOUT_CENTRE, 0);
  for (const n of [5, 6, 7]) await next(page, n);
  await answerAll(page);
  await next(page, 8);
  await answerAll(page);
  await next(page, 9);
  for (const n of [10, 11, 12]) {
    await next(page, n);
    await answerAll(page);
  }
  await expect(page.getByTestId("btn-finish")).toBeVisible();
  await expect(page.getByTestId("btn-explorer")).toHaveCount(0); // not offered before finishing
  // …and the server refuses it with the attempt's own token
  expect(attempt.id).toBeTruthy();
  const r = await request.get(`/api/attempts/${attempt.id}/explorer`, { headers: { "X-Attempt-Token": attempt.token } });
  expect(r.status()).toBe(409);
  expect((await r.json()).errors[0].code).toBe("E_NOT_FINISHED");
  await next(page, 13); // finishes the attempt
  await page.getByTestId("btn-back").click();
  await expect(title(page)).toHaveText(/^12\. /);
  await expect(page.getByTestId("finished")).toBeVisible();
  await page.getByTestId("btn-explorer").click();
  await expect(page.getByTestId("explorer-own")).toBeVisible({ timeout: 60_000 });
  const own = await page.getByTestId("explorer-own").textContent();
  expect(own).toContain("s̄ = 0.8227"); // SPEC §7.2
  const rank = Number(await page.getByTestId("explorer-own").getAttribute("data-rank"));
  expect(rank).toBeGreaterThan(1);
  expect(numbersIn((await page.getByTestId("explorer-summary").textContent()) ?? "")).toEqual(expect.arrayContaining([35280, 18024]));
  await expect(page.locator('[data-testid^="explorer-best-"]')).toHaveCount(12);
  await expect(page.getByTestId("explorer-best-1").locator(".cell.filled")).toHaveCount(3);
  await expect(page.getByTestId("explorer-distribution").locator("canvas")).toHaveCount(1);
  await expect(page.getByTestId("explorer-sweep-slope_deg").locator("canvas")).toHaveCount(1);
  await page.getByTestId("explorer").scrollIntoViewIfNeeded();
  await shots.take("ranking");
});

test("a teacher ranks the layouts of a class design at any time", async ({ page, request }) => {
  const shots = new Shots(page, "explorer-teacher-");
  const cls = await (await request.post("/api/classes", { data: { name: "排名 1 班", teacher_name: "王老师", settings: {} } })).json();
  await page.goto(`/?teacher&class=${cls.code}`);
  await expect(page.getByTestId("teacher-page")).toBeVisible();
  await page.getByTestId("teacher-field-token").fill(cls.teacher_token);
  await page.getByTestId("teacher-btn-results").click();
  await expect(page.getByTestId("teacher-class-info")).toBeVisible();
  await page.getByTestId("teacher-btn-explorer").click(); // SPEC §7.2's design is the default
  await expect(page.getByTestId("explorer-own")).toContainText("s̄ = 0.8227", { timeout: 60_000 });
  await expect(page.locator('[data-testid^="explorer-best-"]')).toHaveCount(12);
  await page.getByTestId("teacher-explorer").scrollIntoViewIfNeeded();
  await shots.take("ranking");
  // a wrong token is refused by the server, and the page says so
  await page.getByTestId("teacher-field-token").fill("wrong");
  await page.getByTestId("teacher-btn-explorer").click();
  await expect(page.getByTestId("teacher-explorer-error")).toContainText("X-Teacher-Token");
  await shots.take("refused");
});
