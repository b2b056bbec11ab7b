<script setup lang="ts">
// The knowledge-point pages of one step (issue 9): tabs, the shared time cursor and the page of
// the chosen point, each with the student's own numbers from the result document.
import { computed, defineAsyncComponent, ref, type Component } from "vue";
import type { ResultDoc } from "../../model/result";
import { state } from "../../stores/experiment";
import TabList from "../common/TabList.vue";
import KpCursor from "./KpCursor.vue";
import { PLACEMENT, pointsOfStep, type PointId } from "./pages";

const props = defineProps<{ step: string; result: ResultDoc }>();
const PAGES: Record<PointId, Component> = {
  com: defineAsyncComponent(() => import("./ComPage.vue")),
  transforms: defineAsyncComponent(() => import("./TransformsPage.vue")),
  velocity: defineAsyncComponent(() => import("./VelocityPage.vue")),
  zmp: defineAsyncComponent(() => import("./ZmpPage.vue")),
  energy: defineAsyncComponent(() => import("./EnergyPage.vue")),
  virtualWork: defineAsyncComponent(() => import("./VirtualWorkPage.vue")),
  lagrange: defineAsyncComponent(() => import("./LagrangePage.vue")),
};
const points = computed(() => pointsOfStep(props.step));
const chosen = ref<PointId | null>(null);
const active = computed<PointId | null>(() =>
  chosen.value && points.value.includes(chosen.value) ? chosen.value : (points.value[0] ?? null),
);
const open = computed(() => state.questions.filter((q) => q.step === props.step && !q.submitted).length);
const locked = (p: PointId) => PLACEMENT[p].afterQuestions && open.value > 0;
</script>

<template>
  <section v-if="points.length" class="kp-panel" data-testid="kp-panel" :aria-label="$t('kp.heading')">
    <h3>{{ $t("kp.heading") }}</h3>
    <TabList
      class="kp-tabs"
      :model-value="active as PointId"
      :tabs="points.map((p) => ({ id: p, label: $t(`kp.points.${p}`) }))"
      :testid="(p) => `kp-tab-${p}`"
      @update:model-value="(p) => (chosen = p)"
    />
    <div v-if="active" role="tabpanel" :data-testid="`kp-page-${active}`">
      <p v-if="locked(active)" class="muted" data-testid="kp-locked">{{ $t("kp.locked") }}</p>
      <template v-else>
        <KpCursor :result="result" />
        <component :is="PAGES[active]" :result="result" />
      </template>
    </div>
  </section>
</template>

<style scoped>
.kp-panel {
  margin: 1rem 0;
  padding: 0.6rem 0.9rem;
  border: 1px solid var(--border, #d0d7de);
  border-radius: 6px;
}
.kp-tabs :deep(button.active) {
  font-weight: 600;
  border-bottom: 2px solid var(--accent, #1d4ed8);
}
</style>
