// The teacher's page (issue #3): a teacher creates a class, a student starts an attempt with its
// code, the teacher sees the student in the results; a second teacher's token is refused for the
// first class ("a teacher only sees their own classes").
import { expect, test } from "@playwright/test";
import { next, Shots, title } from "./flow";

test("a teacher creates a class, sees its student, and another teacher's token is refused", async ({ page, browser, request }) => {
  const shots = new Shots(page, "teacher-");

  // reachable from the student's intro page
  await page.goto("/");
  await page.getByTestId("teacher-link").click();
  await expect(page).toHaveURL(/\?teacher/);
  await expect(page.getByTestId("teacher-page")).toBeVisible();
  await expect(page.getByRole("heading", { level: 1 })).toHaveText("教师页面");

  // a setting outside its SPEC §2.11 range: the error sits next to the field, with the range
  await page.getByTestId("teacher-field-gait-T_su_s").fill("75");
  await expect(page.getByTestId("teacher-error-gait-T_su_s")).toHaveText("gait.T_su_s = 75 超出允许范围 1 – 60 s");
  await page.getByTestId("lang-en").click();
  await expect(page.getByTestId("teacher-error-gait-T_su_s")).toHaveText("gait.T_su_s = 75 is outside the allowed range 1 – 60 s");
  await shots.take("invalid-setting");
  await page.getByTestId("lang-zh-CN").click();
  await page.getByTestId("teacher-field-gait-T_su_s").fill("");
  await expect(page.getByTestId("teacher-error-gait-T_su_s")).toHaveCount(0);

  await page.getByTestId("teacher-field-name").fill("理论力学 2026 春 1 班");
  await page.getByTestId("teacher-field-teacher_name").fill("王老师");
  await page.getByTestId("teacher-field-gait-mu").fill("0.3");
  const created = page.waitForResponse((r) => r.url().endsWith("/api/classes") && r.request().method() === "POST");
  await page.getByTestId("teacher-btn-create").click();
  const body = await (await created).json();
  expect((await created).status()).toBe(201);
  await expect(page.getByTestId("teacher-class-code")).toHaveText(body.code);
  await expect(page.getByTestId("teacher-token")).toHaveText(body.teacher_token);
  await expect(page.getByTestId("teacher-token-note")).toContainText("妥善保管");
  expect(await page.evaluate((c) => localStorage.getItem(`quadlab.teacher_token.${c}`), body.code)).toBe(body.teacher_token);
  await shots.take("created");

  // no student yet
  await page.getByTestId("teacher-btn-open-created").click();
  await expect(page.getByTestId("teacher-results-empty")).toBeVisible();

  // a student (another browser context) starts an attempt with the class code through the UI
  const student = await browser.newContext();
  const sp = await student.newPage();
  await sp.goto("/");
  await expect(title(sp)).toHaveText(/^1\. /);
  await sp.getByTestId("field-student-name").fill("陈同学");
  await sp.getByTestId("field-student-number").fill("20260042");
  await sp.getByTestId("field-class-code").fill(body.code.toLowerCase());
  await next(sp, 2);
  await student.close();

  // the teacher refreshes and sees the student: step 1 done, next the environment, no grade yet
  await page.getByTestId("teacher-btn-results").click();
  const row = page.getByTestId("teacher-row-20260042");
  await expect(row.getByTestId("teacher-cell-name")).toHaveText("陈同学");
  await expect(row.getByTestId("teacher-cell-progress")).toHaveText("已完成 1/13 步 · 下一步：环境");
  await expect(row.getByTestId("teacher-cell-quiz")).toHaveText("0 / 60");
  await expect(row.getByTestId("teacher-cell-grade")).toHaveText("–");
  await expect(row.getByTestId("teacher-cell-finished")).toHaveText("否");
  await expect(page.getByTestId("teacher-class-info")).toContainText("共 1 份实验");
  await shots.take("results");
  await page.getByTestId("lang-en").click();
  await expect(row.getByTestId("teacher-cell-progress")).toHaveText("1/13 steps done · next: Environment");
  await shots.take("results-en");

  // a second teacher's class: its token is refused for the first class (403), in both languages
  const other = await request.post("/api/classes", { data: { name: "另一个班", teacher_name: "李老师" } });
  expect(other.status()).toBe(201);
  const otherToken = (await other.json()).teacher_token as string;
  const direct = await request.get(`/api/classes/${body.code}/results`, { headers: { "X-Teacher-Token": otherToken } });
  expect(direct.status()).toBe(403);

  await page.getByTestId("teacher-field-code").fill(body.code);
  await page.getByTestId("teacher-field-token").fill(otherToken);
  await page.getByTestId("teacher-btn-results").click();
  await expect(page.getByTestId("teacher-results-error")).toHaveText("This token is not this class's: the results cannot be shown.");
  await expect(page.getByTestId("teacher-results-table")).toHaveCount(0);
  await page.getByTestId("lang-zh-CN").click();
  await expect(page.getByTestId("teacher-results-error")).toHaveText("该令牌不属于这个班级，无法查看成绩。");
  await shots.take("forbidden");

  // /#/teacher opens the same page; the code's remembered token fills itself in
  await page.goto(`/?class=${body.code}#/teacher`);
  await expect(page.getByTestId("teacher-page")).toBeVisible();
  await expect(page.getByTestId("teacher-field-token")).toHaveValue(body.teacher_token);
});
