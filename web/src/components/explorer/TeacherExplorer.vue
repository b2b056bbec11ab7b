<script setup lang="ts">
// The teacher's explorer: any design of the class (the class settings apply), at any time
// (POST /api/classes/{code}/explorer; the teacher's session).
import { ref } from "vue";
import { useI18n } from "vue-i18n";
import { classExplorer, type DesignBody, type ExplorerView as View } from "../../api/explorer";
import { defaultDocument } from "../../model/document";
import ExplorerView from "./ExplorerView.vue";
import { messages } from "./messages";

const props = defineProps<{ code: string }>();
const { t, locale } = useI18n({ useScope: "local", messages, inheritLocale: true });

// SPEC §7.2's design as the starting point: the SPEC §2 defaults with its centre-column layout
// (the gait, Δt and s_ref are the class's)
const { frame, legs, slope_deg, swing_trajectory, gravity } = defaultDocument();
const SPEC72 = {
  frame,
  legs,
  slope_deg,
  layout: { "2": "robotic_arm", "5": "radio_antenna", "8": "solar_panel" },
  swing_trajectory,
  gravity,
};
const text = ref(JSON.stringify(SPEC72, null, 1));
const view = ref<View | null>(null);
const error = ref<string | null>(null);
const busy = ref(false);

async function run(): Promise<void> {
  error.value = null;
  let doc: DesignBody; // the server judges what was typed
  try {
    doc = JSON.parse(text.value);
  } catch (e) {
    error.value = t("teacherBadJson", { msg: String((e as Error).message) });
    return;
  }
  busy.value = true;
  view.value = null;
  try {
    view.value = await classExplorer(props.code.trim(), doc);
  } catch (e) {
    const err = e as { message?: string; message_en?: string };
    error.value = (locale.value === "en" ? err.message_en : err.message) ?? String(e);
  } finally {
    busy.value = false;
  }
}
</script>

<template>
  <section class="step" data-testid="teacher-explorer">
    <h2>{{ t("teacherHeading") }}</h2>
    <p class="muted">{{ t("teacherNote") }}</p>
    <textarea v-model="text" rows="8" spellcheck="false" data-testid="teacher-explorer-design" />
    <p>
      <button type="button" class="primary" :disabled="busy" data-testid="teacher-btn-explorer" @click="run">
        {{ busy ? t("loading") : t("open") }}
      </button>
    </p>
    <p v-if="error" class="banner" role="alert" data-testid="teacher-explorer-error">{{ error }}</p>
    <ExplorerView v-if="view" :view="view" />
  </section>
</template>

<style scoped>
textarea {
  width: 100%;
  font-family: monospace;
  font-size: 12px;
}
</style>
