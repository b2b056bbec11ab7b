<script setup lang="ts" generic="T extends string">
// A row of tabs (WAI-ARIA tabs pattern): the chosen tab is selected and is the only one in the
// Tab order; the arrow keys, Home and End move between tabs and choose them.
import { ref } from "vue";

const props = defineProps<{ tabs: readonly { id: T; label: string }[]; testid: (id: T) => string }>();
const chosen = defineModel<T>({ required: true });
const buttons = ref<HTMLButtonElement[]>([]);

function onKey(ev: KeyboardEvent, i: number) {
  const n = props.tabs.length;
  const to = { ArrowRight: i + 1, ArrowDown: i + 1, ArrowLeft: i - 1, ArrowUp: i - 1, Home: 0, End: n - 1 }[ev.key];
  if (to === undefined) return;
  ev.preventDefault();
  const j = (to + n) % n;
  chosen.value = props.tabs[j].id;
  buttons.value[j]?.focus();
}
</script>

<template>
  <div class="tab-list" role="tablist">
    <button
      v-for="(t, i) in tabs"
      :key="t.id"
      ref="buttons"
      type="button"
      role="tab"
      :aria-selected="t.id === chosen"
      :tabindex="t.id === chosen ? 0 : -1"
      :class="{ active: t.id === chosen }"
      :data-testid="testid(t.id)"
      @click="chosen = t.id"
      @keydown="onKey($event, i)"
    >
      {{ t.label }}
    </button>
  </div>
</template>

<style scoped>
.tab-list {
  display: flex;
  flex-wrap: wrap;
  gap: 0.3rem;
}
</style>
