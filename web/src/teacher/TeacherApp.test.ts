import { mount, flushPromises } from "@vue/test-utils";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { makeI18n } from "../i18n";
import TeacherApp from "./TeacherApp.vue";

let calls: { path: string; method: string; body: unknown; token: string | null }[] = [];

function mockFetch(handler: (path: string, method: string, token: string | null) => { status: number; body: unknown }) {
  vi.stubGlobal(
    "fetch",
    vi.fn(async (req: Request) => {
      const text = req.method === "GET" ? "" : await req.text();
      const path = new URL(req.url).pathname;
      const token = req.headers.get("x-teacher-token");
      calls.push({ path, method: req.method, body: text ? JSON.parse(text) : null, token });
      const { status, body } = handler(path, req.method, token);
      return new Response(JSON.stringify(body), { status, headers: { "Content-Type": "application/json" } });
    }),
  );
}

const forbidden = { errors: [{ code: "E_FORBIDDEN", field: "X-Teacher-Token", message: "教师令牌错误", message_en: "wrong teacher token" }] };
const summary = {
  attempt_id: "id1", created_at: "", finished_at: null, grade: null, graded_run_id: null, next_step: 3, quiz_max: 60,
  quiz_points: 0, runs: 0, stability_max: 40, stability_points: null, status: "in_progress", student_name: "李四", student_number: "S-7",
};

beforeEach(() => {
  calls = [];
  localStorage.clear();
  mockFetch((path, method, token) => {
    if (path === "/api/classes" && method === "POST") return { status: 201, body: { code: "ABC123", name: "力学 1 班", teacher_token: "tok-1" } };
    if (path === "/api/classes/ABC123/results") {
      return token === "tok-1"
        ? { status: 200, body: { code: "ABC123", name: "力学 1 班", teacher_name: "王老师", attempts: [summary] } }
        : { status: 403, body: forbidden };
    }
    return { status: 404, body: { errors: [] } };
  });
});
afterEach(() => vi.unstubAllGlobals());

const mountPage = (locale: "zh-CN" | "en" = "zh-CN") => mount(TeacherApp, { global: { plugins: [makeI18n(locale)] } });

describe("TeacherApp", () => {
  it("shows a range error next to the field, in the user's language, and sends nothing", async () => {
    const w = mountPage("en");
    await w.get('[data-testid="teacher-field-gait-T_su_s"]').setValue("75");
    expect(w.get('[data-testid="teacher-error-gait-T_su_s"]').text()).toBe("gait.T_su_s = 75 is outside the allowed range 1 – 60 s");
    await w.get('[data-testid="teacher-btn-create"]').trigger("submit");
    await flushPromises();
    expect(w.find('[data-testid="teacher-error-name"]').text()).toBe("enter the class name");
    expect(calls).toEqual([]);
  });

  it("creates a class with the settings set, shows the code and the token once, keeps the token", async () => {
    const w = mountPage();
    await w.get('[data-testid="teacher-field-name"]').setValue("力学 1 班");
    await w.get('[data-testid="teacher-field-teacher_name"]').setValue("王老师");
    await w.get('[data-testid="teacher-field-gait-mu"]').setValue("0.3");
    await w.get("form").trigger("submit");
    await flushPromises();
    expect(calls[0]).toMatchObject({ path: "/api/classes", method: "POST", body: { name: "力学 1 班", teacher_name: "王老师", settings: { gait: { mu: 0.3 } } } });
    expect(w.get('[data-testid="teacher-class-code"]').text()).toBe("ABC123");
    expect(w.get('[data-testid="teacher-token"]').text()).toBe("tok-1");
    expect(w.get('[data-testid="teacher-token-note"]').text()).toContain("保管");
    expect(localStorage.getItem("quadlab.teacher_token.ABC123")).toBe("tok-1");
  });

  it("lists the class's attempts with the token, and says a wrong token is not this class's", async () => {
    const w = mountPage("en");
    await w.get('[data-testid="teacher-field-code"]').setValue("ABC123");
    await w.get('[data-testid="teacher-field-token"]').setValue("someone-else");
    await w.get('[data-testid="teacher-btn-results"]').trigger("submit");
    await flushPromises();
    expect(calls.at(-1)).toMatchObject({ path: "/api/classes/ABC123/results", token: "someone-else" });
    expect(w.get('[data-testid="teacher-results-error"]').text()).toBe("This token is not this class's: the results cannot be shown.");
    expect(w.find('[data-testid="teacher-results-table"]').exists()).toBe(false);

    await w.get('[data-testid="teacher-field-token"]').setValue("tok-1");
    await w.get('[data-testid="teacher-btn-results"]').trigger("submit");
    await flushPromises();
    expect(w.find('[data-testid="teacher-results-error"]').exists()).toBe(false);
    const row = w.get('[data-testid="teacher-row-S-7"]');
    expect(row.get('[data-testid="teacher-cell-name"]').text()).toBe("李四");
    // next_step 3: steps 1–2 done, the frame is next
    expect(row.get('[data-testid="teacher-cell-progress"]').text()).toBe("2/13 steps done · next: Frame");
    expect(row.get('[data-testid="teacher-cell-grade"]').text()).toBe("–");
  });

  it("shows the 403 message in Chinese by default", async () => {
    const w = mountPage();
    await w.get('[data-testid="teacher-field-code"]').setValue("ABC123");
    await w.get('[data-testid="teacher-field-token"]').setValue("x");
    await w.get('[data-testid="teacher-btn-results"]').trigger("submit");
    await flushPromises();
    expect(w.get('[data-testid="teacher-results-error"]').text()).toBe("该令牌不属于这个班级，无法查看成绩。");
  });
});
