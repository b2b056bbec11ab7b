<script setup lang="ts">
import { computed, watch, type Component } from "vue";
import { useI18n } from "vue-i18n";
import BusyOverlay from "./components/common/BusyOverlay.vue";
import LanguageSwitch from "./components/common/LanguageSwitch.vue";
import ProgressBar from "./components/common/ProgressBar.vue";
import RunOutcome from "./components/common/RunOutcome.vue";
import { INPUT_STEPS, STEP_IDS, stepNumber, type StepId } from "./model/steps";
import { stripSpecRefs } from "./model/studentText";
import { back, markOpened, saveAndNext, state, stepErrors } from "./stores/experiment";
import StepDynamics from "./views/StepDynamics.vue";
import StepEnvironment from "./views/StepEnvironment.vue";
import StepFrame from "./views/StepFrame.vue";
import StepGait from "./views/StepGait.vue";
import StepInstruments from "./views/StepInstruments.vue";
import StepIntro from "./views/StepIntro.vue";
import StepKinematics from "./views/StepKinematics.vue";
import StepLegs from "./views/StepLegs.vue";
import StepMasses from "./views/StepMasses.vue";
import StepReport from "./views/StepReport.vue";
import StepResult from "./views/StepResult.vue";
import StepStability from "./views/StepStability.vue";
import StepWalk from "./views/StepWalk.vue";

const VIEWS: Record<StepId, Component> = {
  intro: StepIntro,
  environment: StepEnvironment,
  frame: StepFrame,
  instruments: StepInstruments,
  legs: StepLegs,
  gait: StepGait,
  masses: StepMasses,
  kinematics: StepKinematics,
  walk: StepWalk,
  stability: StepStability,
  dynamics: StepDynamics,
  result: StepResult,
  report: StepReport,
};
const { locale } = useI18n();
const current = computed(() => state.steps.current);
const blocked = computed(() => stepErrors(current.value).length > 0);
const isLast = computed(() => current.value === "report");
const introMissing = computed(() => current.value === "intro" && (!state.student.name.trim() || !state.student.number.trim()));
// the server refuses a quiz step with an open question (E_QUESTIONS_OPEN)
const openQuestions = computed(() => state.questions.some((q) => q.step === current.value && !q.submitted));
const nextBlocked = computed(
  () =>
    blocked.value ||
    introMissing.value ||
    openQuestions.value ||
    (current.value === "result" && state.result?.status !== "completed"),
);

watch(current, (s) => void markOpened(s));
</script>

<template>
  <header class="top no-print">
    <div>
      <h1>{{ $t("app.title") }}</h1>
      <small class="muted">{{ $t("app.subtitle") }}</small>
    </div>
    <LanguageSwitch />
  </header>
  <ProgressBar class="no-print" />
  <main>
    <h2 data-testid="step-title">{{ stepNumber(current) }}. {{ $t(`steps.${current}`) }}</h2>
    <p v-if="state.error" class="error banner" role="alert" data-testid="api-error">
      {{ stripSpecRefs(locale === "en" ? state.error.message_en : state.error.message) }}
    </p>
    <RunOutcome v-if="state.lastStop && INPUT_STEPS.includes(current)" :result="state.lastStop" reminder />
    <component :is="VIEWS[current]" :data-testid="`view-${current}`" />
    <footer class="nav no-print">
      <button type="button" data-testid="btn-back" :disabled="current === STEP_IDS[0]" @click="back">{{ $t("app.back") }}</button>
      <button v-if="!isLast" type="button" class="primary" data-testid="btn-next" :disabled="nextBlocked" @click="saveAndNext">
        {{ current === "gait" ? $t("gait.run") : $t("app.next") }}
      </button>
    </footer>
  </main>
  <BusyOverlay />
</template>
