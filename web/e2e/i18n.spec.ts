// Chinese by default, English on the switch; invalid input shows its error next to the field, with
// the allowed range, in the user's language (issue #3).
import { expect, test } from "@playwright/test";
import { intro, next, Shots, title } from "./flow";

test("zh-CN by default, English after the switch", async ({ page }) => {
  const shots = new Shots(page, "lang-");
  await page.goto("/");
  await expect(page.locator("html")).toHaveAttribute("lang", /zh/);
  await expect(page.getByRole("heading", { level: 1 })).toHaveText("低重力环境四足机器人虚拟仿真实验");
  await expect(title(page)).toHaveText("1. 实验介绍");
  await expect(page.getByTestId("lang-zh-CN")).toHaveAttribute("aria-pressed", "true");
  await shots.take("zh");
  await page.getByTestId("lang-en").click();
  await expect(page.locator("html")).toHaveAttribute("lang", "en");
  await expect(title(page)).toHaveText("1. Introduction");
  await expect(page.getByRole("heading", { level: 1 })).not.toHaveText("低重力环境四足机器人虚拟仿真实验");
  await expect(page.getByTestId("btn-next")).toHaveText("Next");
  await shots.take("en");
  await page.getByTestId("lang-zh-CN").click();
  await expect(title(page)).toHaveText("1. 实验介绍");
});

test("a frame length of 1300 mm shows the 600–1200 range next to the field, in both languages", async ({ page }) => {
  const shots = new Shots(page, "invalid-");
  await intro(page, "赵六", "20260004");
  await next(page, 2);
  await next(page, 3);
  const field = page.getByTestId("field-frame-length_mm");
  await field.fill("1300");
  const error = page.getByTestId("error-frame-length_mm");
  await expect(error).toBeVisible();
  await expect(error).toContainText("600");
  await expect(error).toContainText("1200");
  await expect(error).toContainText(/[\u4e00-\u9fff]/); // in Chinese
  await expect(field).toHaveAttribute("aria-invalid", "true");
  // next to its field: in the same field box, just below the input
  const box = page.locator(".field", { has: field });
  await expect(box.getByTestId("error-frame-length_mm")).toBeVisible();
  const fb = (await field.boundingBox())!;
  const eb = (await error.boundingBox())!;
  expect(eb.y).toBeGreaterThan(fb.y);
  expect(eb.y - (fb.y + fb.height)).toBeLessThan(80);
  await expect(page.getByTestId("btn-next")).toBeDisabled();
  await shots.take("zh");
  await page.getByTestId("lang-en").click();
  await expect(error).toContainText("600");
  await expect(error).toContainText("1200");
  await expect(error).not.toContainText(/[\u4e00-\u9fff]/);
  await shots.take("en");
  // typed back into range: the error goes and the step may be left
  await field.fill("1200");
  await expect(error).toHaveCount(0);
  await expect(page.getByTestId("btn-next")).toBeEnabled();
});
