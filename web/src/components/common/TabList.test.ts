import { mount } from "@vue/test-utils";
import { describe, expect, it } from "vitest";
import TabList from "./TabList.vue";

const TABS = [
  { id: "a", label: "A" },
  { id: "b", label: "B" },
  { id: "c", label: "C" },
] as const;

function tabs(chosen: string) {
  return mount(TabList, {
    props: { tabs: TABS, testid: (id: string) => `tab-${id}`, modelValue: chosen },
    attachTo: document.body,
  });
}

describe("TabList (WAI-ARIA tabs)", () => {
  it("marks the chosen tab selected and makes it the only Tab stop", () => {
    const w = tabs("b");
    const b = w.findAll("button");
    expect(b.map((x) => x.attributes("aria-selected"))).toEqual(["false", "true", "false"]);
    expect(b.map((x) => x.attributes("tabindex"))).toEqual(["-1", "0", "-1"]);
    expect(w.find('[role="tablist"]').exists()).toBe(true);
    w.unmount();
  });

  it("chooses with a click and moves with the arrow keys, Home and End (wrapping around)", async () => {
    const w = tabs("a");
    await w.find('[data-testid="tab-c"]').trigger("click");
    await w.find('[data-testid="tab-a"]').trigger("keydown", { key: "ArrowRight" });
    await w.find('[data-testid="tab-b"]').trigger("keydown", { key: "End" });
    await w.find('[data-testid="tab-c"]').trigger("keydown", { key: "ArrowRight" });
    await w.find('[data-testid="tab-a"]').trigger("keydown", { key: "ArrowLeft" });
    await w.find('[data-testid="tab-c"]').trigger("keydown", { key: "Home" });
    await w.find('[data-testid="tab-a"]').trigger("keydown", { key: "x" });
    expect(w.emitted("update:modelValue")?.map((e) => e[0])).toEqual(["c", "b", "c", "a", "c", "a"]);
    w.unmount();
  });
});
