<script setup lang="ts">
// The teacher's page (/?teacher or /#/teacher): create a class, then read its results with the
// class code and the teacher token.
import TeacherExplorer from "../components/explorer/TeacherExplorer.vue";
import { computed, reactive, ref } from "vue";
import { useI18n } from "vue-i18n";
import { ApiError } from "../api/client";
import LanguageSwitch from "../components/common/LanguageSwitch.vue";
import { rangeText } from "../model/validate";
import { UNITS } from "../model/units";
import { classResults, createClass, type ClassCreated, type ClassResults } from "./api";
import { emptyForm, loadToken, resultRows, saveToken, SETTING_FIELDS, settingsBody, validateForm } from "./model";

const { locale, t } = useI18n();
const tid = (field: string) => field.replace(/\./g, "-");

const studentHref = computed(() => (locale.value === "en" ? "/?lang=en" : "/"));
const bi = (m: { message: string; message_en: string }) => (locale.value === "en" ? m.message_en : m.message);

// --- create a class --------------------------------------------------------------------------
const form = reactive(emptyForm());
const touched = ref(false);
const errors = computed(() => validateForm(form));
const errorsOf = (field: string) => (touched.value || (field !== "name" && field !== "teacher_name") ? errors.value.filter((e) => e.field === field) : []);
const created = ref<ClassCreated | null>(null);
const createError = ref<{ message: string; message_en: string } | null>(null);
const creating = ref(false);

async function create() {
  touched.value = true;
  createError.value = null;
  if (errors.value.length || creating.value) return;
  creating.value = true;
  try {
    const c = await createClass({
      name: form.name.trim(),
      teacher_name: form.teacher_name.trim(),
      settings: settingsBody(form.settings),
    });
    created.value = c;
    saveToken(localStorage, c.code, c.teacher_token);
    lookup.code = c.code;
    lookup.token = c.teacher_token;
  } catch (e) {
    createError.value = failure(e);
  } finally {
    creating.value = false;
  }
}

// --- results ----------------------------------------------------------------------------------
const lookup = reactive({ code: new URLSearchParams(location.search).get("class") ?? "", token: "" });
if (lookup.code) lookup.token = loadToken(localStorage, lookup.code);
const results = ref<ClassResults | null>(null);
const rows = computed(() => (results.value ? resultRows(results.value.attempts) : []));
const resultsError = ref<{ message: string; message_en: string } | null>(null);
const loading = ref(false);
const loadedAt = ref<Date | null>(null);

function onCode() {
  const saved = loadToken(localStorage, lookup.code);
  if (saved) lookup.token = saved;
}

async function load() {
  resultsError.value = null;
  if (!lookup.code.trim() || !lookup.token.trim() || loading.value) return;
  loading.value = true;
  try {
    results.value = await classResults(lookup.code, lookup.token);
    loadedAt.value = new Date();
    saveToken(localStorage, results.value.code, lookup.token.trim());
  } catch (e) {
    results.value = null;
    resultsError.value = failure(e, lookup.code.trim());
  } finally {
    loading.value = false;
  }
}

function failure(e: unknown, code = ""): { message: string; message_en: string } {
  if (e instanceof ApiError) {
    if (e.status === 403) return { message: t("teacher.results.forbidden", {}, { locale: "zh-CN" }), message_en: t("teacher.results.forbidden", {}, { locale: "en" }) };
    if (e.status === 404 && code) return { message: t("teacher.results.notFound", { code }, { locale: "zh-CN" }), message_en: t("teacher.results.notFound", { code }, { locale: "en" }) };
    return { message: e.message, message_en: e.message_en };
  }
  return { message: `请求失败：${String(e)}`, message_en: `The request failed: ${String(e)}` };
}

function openCreated() {
  if (!created.value) return;
  lookup.code = created.value.code;
  lookup.token = created.value.teacher_token;
  void load();
}
</script>

<template>
  <header class="top">
    <div>
      <h1>{{ $t("teacher.title") }}</h1>
      <small class="muted">{{ $t("teacher.subtitle") }}</small>
    </div>
    <div class="row">
      <a :href="studentHref" class="to-student" data-testid="teacher-to-student">{{ $t("teacher.toStudent") }}</a>
      <LanguageSwitch />
    </div>
  </header>
  <main data-testid="teacher-page">
    <section class="step" data-testid="teacher-create">
      <h2>{{ $t("teacher.create.heading") }}</h2>
      <form novalidate @submit.prevent="create">
        <div class="form-grid">
          <div class="field" :class="{ invalid: errorsOf('name').length }">
            <label for="t-name">{{ $t("teacher.create.name") }}</label>
            <input id="t-name" v-model="form.name" data-testid="teacher-field-name" />
            <small v-for="e in errorsOf('name')" :key="e.code" class="error" role="alert" data-testid="teacher-error-name">{{ bi(e) }}</small>
          </div>
          <div class="field" :class="{ invalid: errorsOf('teacher_name').length }">
            <label for="t-teacher">{{ $t("teacher.create.teacherName") }}</label>
            <input id="t-teacher" v-model="form.teacher_name" data-testid="teacher-field-teacher_name" />
            <small v-for="e in errorsOf('teacher_name')" :key="e.code" class="error" role="alert" data-testid="teacher-error-teacher_name">{{
              bi(e)
            }}</small>
          </div>
        </div>
        <fieldset>
          <legend>{{ $t("teacher.create.settings") }}</legend>
          <div class="settings-grid">
            <div v-for="f in SETTING_FIELDS" :key="f.field" class="field" :class="{ invalid: errorsOf(f.field).length }">
              <label :for="`t-${tid(f.field)}`">{{ $t(`teacher.fields.${tid(f.field)}`) }} <code>{{ f.field }}</code></label>
              <div class="row">
                <input
                  :id="`t-${tid(f.field)}`"
                  v-model="form.settings[f.field]"
                  type="text"
                  inputmode="decimal"
                  :aria-invalid="errorsOf(f.field).length > 0"
                  :data-testid="`teacher-field-${tid(f.field)}`"
                />
                <span class="unit">{{ UNITS[f.range.unit] }}</span>
              </div>
              <small class="range">{{ $t("field.range", { r: rangeText(f.range) }) }}</small>
              <small v-for="e in errorsOf(f.field)" :key="e.code + e.message" class="error" role="alert" :data-testid="`teacher-error-${tid(f.field)}`">{{
                bi(e)
              }}</small>
            </div>
          </div>
          <small class="muted">{{ $t("teacher.create.settingsNote") }}</small>
        </fieldset>
        <button type="submit" class="primary" :disabled="creating || (touched && errors.length > 0)" data-testid="teacher-btn-create">
          {{ $t("teacher.create.submit") }}
        </button>
        <small v-if="createError" class="error" role="alert" data-testid="teacher-create-error">{{ bi(createError) }}</small>
      </form>
      <div v-if="created" class="live created" data-testid="teacher-created">
        <strong>{{ $t("teacher.create.done") }}{{ $t("teacher.colon") }}{{ created.name }}</strong>
        <p>
          {{ $t("teacher.create.code") }}{{ $t("teacher.colon") }}<code class="big" data-testid="teacher-class-code">{{ created.code }}</code>
        </p>
        <p>
          {{ $t("teacher.create.token") }}{{ $t("teacher.colon") }}<code data-testid="teacher-token">{{ created.teacher_token }}</code>
        </p>
        <p class="banner" data-testid="teacher-token-note">{{ $t("teacher.create.secret") }}</p>
        <button type="button" data-testid="teacher-btn-open-created" @click="openCreated">{{ $t("teacher.create.open") }}</button>
      </div>
    </section>

    <section class="step" data-testid="teacher-results">
      <h2>{{ $t("teacher.results.heading") }}</h2>
      <form class="row" novalidate @submit.prevent="load">
        <label>{{ $t("teacher.results.code") }} <input v-model="lookup.code" data-testid="teacher-field-code" @change="onCode" /></label>
        <label>{{ $t("teacher.results.token") }} <input v-model="lookup.token" type="password" autocomplete="off" data-testid="teacher-field-token" /></label>
        <button type="submit" class="primary" :disabled="loading || !lookup.code.trim() || !lookup.token.trim()" data-testid="teacher-btn-results">
          {{ results ? $t("teacher.results.refresh") : $t("teacher.results.load") }}
        </button>
      </form>
      <p v-if="resultsError" class="banner" role="alert" data-testid="teacher-results-error">{{ bi(resultsError) }}</p>
      <template v-if="results">
        <p data-testid="teacher-class-info">
          {{ $t("teacher.results.classInfo", { name: results.name, teacher: results.teacher_name, n: results.attempts.length }) }}
          <small v-if="loadedAt" class="muted">{{ $t("teacher.results.loadedAt", { time: loadedAt.toLocaleTimeString(locale) }) }}</small>
        </p>
        <p v-if="!rows.length" class="muted" data-testid="teacher-results-empty">{{ $t("teacher.results.empty") }}</p>
        <table v-else data-testid="teacher-results-table">
          <thead>
            <tr>
              <th>{{ $t("teacher.results.student") }}</th>
              <th>{{ $t("teacher.results.number") }}</th>
              <th>{{ $t("teacher.results.progress") }}</th>
              <th>{{ $t("teacher.results.quiz") }}</th>
              <th>{{ $t("teacher.results.stability") }}</th>
              <th>{{ $t("teacher.results.grade") }}</th>
              <th>{{ $t("teacher.results.runs") }}</th>
              <th>{{ $t("teacher.results.finished") }}</th>
            </tr>
          </thead>
          <tbody>
            <tr v-for="r in rows" :key="r.id" :data-testid="`teacher-row-${r.number}`">
              <td data-testid="teacher-cell-name">{{ r.name }}</td>
              <td data-testid="teacher-cell-number">{{ r.number }}</td>
              <td data-testid="teacher-cell-progress">
                {{ $t("teacher.results.stepsDone", { done: r.stepsDone }) }} ·
                {{ r.nextStep ? $t("teacher.results.next", { step: $t(`steps.${r.nextStep}`) }) : $t("teacher.results.allDone") }}
              </td>
              <td data-testid="teacher-cell-quiz">{{ r.quiz }}</td>
              <td data-testid="teacher-cell-stability">{{ r.stability }}</td>
              <td data-testid="teacher-cell-grade">{{ r.grade }}</td>
              <td data-testid="teacher-cell-runs">
                {{ r.runs === 0 ? $t("teacher.results.noRuns") : r.graded ? $t("teacher.results.runsGraded", { n: r.runs }) : $t("teacher.results.runsUngraded", { n: r.runs }) }}
              </td>
              <td data-testid="teacher-cell-finished">{{ r.finished ? $t("teacher.results.yes") : $t("teacher.results.no") }}</td>
            </tr>
          </tbody>
        </table>
      </template>
    </section>
    <TeacherExplorer v-if="results" :code="lookup.code" :token="lookup.token" />
  </main>
</template>

<style scoped>
.settings-grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(260px, 1fr)); gap: 0 16px; }
.created { margin-top: 12px; }
.created code.big { font-size: 20px; font-weight: 700; letter-spacing: 2px; }
.to-student { color: #fff; margin-right: 12px; }
code { font-size: 12px; color: #475569; }
</style>
