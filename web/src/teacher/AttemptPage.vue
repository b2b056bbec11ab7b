<script setup lang="ts">
// A teacher opens a student's attempt (read-only): the design, the runs (each replayed in 3D with
// the same plots as the student saw), the answers with points, and the step record with times and
// repeat counts.
import { computed, onMounted, ref } from "vue";
import { useI18n } from "vue-i18n";
import * as API from "../api";
import * as Acc from "../api/accounts";
import KatexFormula from "../components/common/KatexFormula.vue";
import RichText from "../components/common/RichText.vue";
import WalkSlot from "../components/common/WalkSlot.vue";
import { resumeDocument } from "../model/resume";
import type { ResultDoc } from "../model/result";
import { doneSteps } from "../model/resume";
import { formatAny } from "../model/units";
import { useFormErrors } from "../pages/form";
import { navigate, route } from "../router";
import { PLOT_STRIDE } from "../stores/experiment";

const { locale } = useI18n();
const id = computed(() => (route.value.name === "teacherAttempt" ? route.value.id : ""));
const att = ref<API.AttemptState | null>(null);
const questions = ref<API.Question[]>([]);
const events = ref<Acc.StepEvent[]>([]);
const replay = ref<{ runId: number; result: ResultDoc } | null>(null);
const errs = useFormErrors([]);
const loadingRun = ref<number | null>(null);
const design = computed(() =>
  att.value ? resumeDocument(att.value.design as Record<string, unknown>, doneSteps(att.value.steps)) : null,
);
const when = (iso: string | null | undefined) => (iso ? new Date(iso).toLocaleString(locale.value) : "–");
const secs = (a: string | null | undefined, b: string | null | undefined) =>
  a && b ? `${Math.max(0, Math.round((Date.parse(b) - Date.parse(a)) / 1000))} s` : "–";

onMounted(async () => {
  try {
    const info = { id: id.value, token: null };
    att.value = await API.getAttempt(info);
    [questions.value, events.value] = await Promise.all([API.listQuestions(info), Acc.attemptEvents(id.value)]);
    const runs = att.value.runs_list;
    if (runs.length) await openRun(runs[runs.length - 1].id);
  } catch (e) {
    errs.set(e);
  }
});

async function openRun(runId: number) {
  loadingRun.value = runId;
  try {
    const doc = await Acc.runResult(id.value, runId, PLOT_STRIDE);
    replay.value = { runId, result: doc };
  } catch (e) {
    errs.set(e);
  } finally {
    loadingRun.value = null;
  }
}
const back = () =>
  att.value?.class_code ? navigate({ name: "teacherClass", code: att.value.class_code }) : history.back();
</script>

<template>
  <main data-testid="teacher-attempt">
    <p>
      <a href="#" @click.prevent="back">← {{ $t("teacher.attempt.back") }}</a>
    </p>
    <p v-for="m in errs.general.value" :key="m" class="error banner" role="alert">{{ m }}</p>
    <template v-if="att">
      <h2 data-testid="attempt-heading">
        {{ $t("teacher.attempt.heading", { name: att.student_name, number: att.student_number }) }}
      </h2>
      <p>
        {{ $t(`acc.status.${att.status}`) }} · {{ $t("acc.stepOf", { n: Math.min(att.next_step, 13) }) }} ·
        {{ $t("acc.grade") }}: <b data-testid="attempt-grade">{{ att.grade ?? "–" }}</b>
      </p>

      <h3>{{ $t("teacher.attempt.design") }}</h3>
      <pre class="design" data-testid="attempt-design">{{ JSON.stringify(att.design, null, 1) }}</pre>

      <h3>{{ $t("teacher.attempt.runs") }}</h3>
      <p v-if="!att.runs_list.length" class="muted">{{ $t("teacher.attempt.noRuns") }}</p>
      <table v-else class="grid" data-testid="attempt-runs">
        <thead>
          <tr>
            <th>#</th>
            <th>{{ $t("teacher.attempt.status") }}</th>
            <th>{{ $t("teacher.attempt.dt") }}</th>
            <th>s̄</th>
            <th>{{ $t("teacher.gradebook.stability") }}</th>
            <th>{{ $t("teacher.attempt.counts") }}</th>
            <th>{{ $t("teacher.attempt.started") }}</th>
            <th></th>
          </tr>
        </thead>
        <tbody>
          <tr v-for="r in att.runs_list" :key="r.id" :class="{ active: replay?.runId === r.id }">
            <td>{{ r.id }}</td>
            <td :data-testid="`run-status-${r.id}`">{{ r.status }}</td>
            <td>{{ r.dt_s }}</td>
            <td>{{ r.s_bar === null ? "–" : formatAny(r.s_bar) }}</td>
            <td>{{ r.stability_points_rounded }}</td>
            <td>{{ r.counts_for_grade ? $t("teacher.attempt.yes") : $t("teacher.attempt.no") }}</td>
            <td>{{ when(r.created_at) }}</td>
            <td>
              <button
                type="button"
                :disabled="loadingRun !== null"
                :data-testid="`replay-${r.id}`"
                @click="openRun(r.id)"
              >
                {{ $t("teacher.attempt.replay") }}
              </button>
            </td>
          </tr>
        </tbody>
      </table>
      <section v-if="replay && design" class="replay" data-testid="attempt-replay">
        <WalkSlot :result="replay.result" :design="design" mode="walk" />
      </section>

      <h3>{{ $t("teacher.attempt.answers") }}</h3>
      <table class="grid" data-testid="attempt-answers">
        <thead>
          <tr>
            <th>#</th>
            <th>{{ $t("teacher.attempt.question") }}</th>
            <th>{{ $t("teacher.attempt.answer") }}</th>
            <th>{{ $t("teacher.attempt.points") }}</th>
            <th>{{ $t("teacher.attempt.reference") }}</th>
          </tr>
        </thead>
        <tbody>
          <tr v-for="(q, i) in questions" :key="q.id" :data-testid="`answer-row-${q.id}`">
            <td>{{ i + 1 }}</td>
            <td><RichText :text="locale === 'en' ? q.prompt_en : q.prompt_zh" /></td>
            <td>{{ q.submitted ? formatAny(q.answer) : "–" }}</td>
            <td>{{ q.submitted ? `${q.points ?? 0} / 5` : "–" }}</td>
            <td>
              <template v-if="q.reference">
                <KatexFormula v-if="q.reference.formula" :tex="String(q.reference.formula)" :display="false" />
                <span v-if="q.reference.value !== undefined">
                  = {{ formatAny(q.reference.value) }} {{ q.reference.unit ?? "" }}</span
                >
                <span v-if="q.reference.option !== undefined"> ({{ q.reference.option }})</span>
              </template>
            </td>
          </tr>
        </tbody>
      </table>

      <h3>{{ $t("teacher.attempt.steps") }}</h3>
      <table class="grid" data-testid="attempt-steps">
        <thead>
          <tr>
            <th>{{ $t("teacher.attempt.step") }}</th>
            <th>{{ $t("teacher.attempt.started") }}</th>
            <th>{{ $t("teacher.attempt.ended") }}</th>
            <th>{{ $t("teacher.attempt.duration") }}</th>
            <th>{{ $t("teacher.attempt.repeats") }}</th>
          </tr>
        </thead>
        <tbody>
          <tr v-for="s in att.steps" :key="s.number" :data-testid="`step-row-${s.number}`">
            <td>{{ s.number }}. {{ locale === "en" ? s.title_en : s.title_zh }}</td>
            <td>{{ when(s.started_at) }}</td>
            <td>{{ when(s.ended_at) }}</td>
            <td>{{ secs(s.started_at, s.ended_at) }}</td>
            <td :data-testid="`step-repeats-${s.number}`">{{ s.repeat_count }}</td>
          </tr>
        </tbody>
      </table>
      <details>
        <summary>{{ $t("teacher.attempt.events") }} ({{ events.length }})</summary>
        <table class="grid" data-testid="attempt-events">
          <tr v-for="(e, i) in events" :key="i">
            <td>{{ e.number }}. {{ e.name }}</td>
            <td>#{{ e.repeat }}</td>
            <td>{{ when(e.started_at) }}</td>
            <td>{{ when(e.ended_at) }}</td>
            <td>
              <code>{{ JSON.stringify(e.inputs) }}</code>
            </td>
          </tr>
        </table>
      </details>
    </template>
  </main>
</template>
