<script setup lang="ts">
// One class of the teacher: enrolment, release, the gradebook (sorted, filtered and paged by the
// server; refreshed every 15 s and when the window regains focus), the settings with their labels,
// ranges and SPEC defaults, the students and the roster import, the audit log.
import { computed, onBeforeUnmount, onMounted, reactive, ref, watch } from "vue";
import { useI18n } from "vue-i18n";
import * as Acc from "../api/accounts";
import TabList from "../components/common/TabList.vue";
import TeacherExplorer from "../components/explorer/TeacherExplorer.vue";
import { rangeText } from "../model/validate";
import { useFormErrors } from "../pages/form";
import { navigate, route } from "../router";
import {
  defaultGradebookQuery,
  gradebookQuery,
  GRADEBOOK_SORTS,
  pageCount,
  RUN_FILTERS,
  SETTING_FIELDS,
  settingsBody,
  settingsForm,
  sortBy,
  validateSettings,
  type GradebookSort,
} from "./model";

const { t, locale } = useI18n();
const code = computed(() => (route.value.name === "teacherClass" ? route.value.code : ""));
const cls = ref<Acc.ClassView | null>(null);
const TABS = ["gradebook", "settings", "students", "audit", "explorer"] as const;
const tab = ref<(typeof TABS)[number]>("gradebook");
const top = useFormErrors([]);
const bi = (m: { message: string; message_en: string }) => (locale.value === "en" ? m.message_en : m.message);
const when = (iso: string | null) => (iso ? new Date(iso).toLocaleString(locale.value) : "–");
const tid = (field: string) => field.replace(/\./g, "-");

async function loadClass() {
  try {
    cls.value = await Acc.getClass(code.value);
    form.settings = settingsForm(cls.value.settings);
    Object.assign(policy, policyOf(cls.value));
    physicsCheck.value = (cls.value.settings as Record<string, unknown> | null)?.physics_check !== false;
  } catch (e) {
    top.set(e);
  }
}

// --- header actions ----------------------------------------------------------------------------
async function act(fn: () => Promise<Acc.ClassView>) {
  top.clear();
  try {
    cls.value = await fn();
  } catch (e) {
    top.set(e);
  }
}
const toggleEnrolment = () => act(() => Acc.updateClass(code.value, { enrolment_open: !cls.value!.enrolment_open }));
const newJoin = () => act(() => Acc.newJoinCode(code.value));
async function release() {
  if (!window.confirm(t("teacher.releaseConfirm"))) return;
  await act(() => Acc.releaseClass(code.value));
  await loadGradebook();
}

// --- gradebook ---------------------------------------------------------------------------------
const query = reactive(defaultGradebookQuery());
const book = ref<Acc.Gradebook | null>(null);
const bookErrs = useFormErrors([]);
const updatedAt = ref<Date | null>(null);
const pages = computed(() => (book.value ? pageCount(book.value.total, book.value.page_size) : 1));
const exportHref = (format: "csv" | "xlsx") =>
  `/api/classes/${encodeURIComponent(code.value)}/gradebook?${gradebookQuery(query, format)}`;
const COLUMNS: { sort: GradebookSort; label: string }[] = [
  { sort: "student_number", label: "teacher.gradebook.number" },
  { sort: "name", label: "teacher.gradebook.name" },
  { sort: "attempts", label: "teacher.gradebook.attempts" },
  { sort: "grade", label: "teacher.gradebook.grade" },
  { sort: "quiz_points", label: "teacher.gradebook.quiz" },
  { sort: "s_bar", label: "teacher.gradebook.sbar" },
  { sort: "stability_points", label: "teacher.gradebook.stability" },
  { sort: "status", label: "teacher.gradebook.lastRun" },
  { sort: "time_used_s", label: "teacher.gradebook.time" },
];
void GRADEBOOK_SORTS;

let inflight = false;
async function loadGradebook() {
  if (inflight || !code.value) return;
  inflight = true;
  try {
    book.value = await Acc.gradebook(code.value, gradebookQuery(query));
    updatedAt.value = new Date();
    bookErrs.clear();
  } catch (e) {
    bookErrs.set(e);
  } finally {
    inflight = false;
  }
}
function sort(s: GradebookSort) {
  Object.assign(query, sortBy(query, s));
}
let searchTimer: ReturnType<typeof setTimeout> | undefined;
watch(
  () => [query.sort, query.order, query.status, query.page, query.pageSize],
  () => void loadGradebook(),
);
watch(
  () => query.q,
  () => {
    clearTimeout(searchTimer);
    searchTimer = setTimeout(() => {
      query.page = 1;
      void loadGradebook();
    }, 300);
  },
);
const fmt = (x: number | null | undefined, d = 2) =>
  x === null || x === undefined ? "–" : String(Number(x.toFixed(d)));
function lastRunText(r: Acc.LastRun | null): string {
  if (!r) return "–";
  if (r.status === "fell") return t("teacher.gradebook.fellAt", { phase: r.phase ?? "?", t: fmt(r.t_s) });
  if (r.status === "unreachable")
    return t("teacher.gradebook.unreachableAt", { leg: r.leg ?? "?", reason: r.reason ?? "?", t: fmt(r.t_s) });
  return t("teacher.gradebook.completedAt");
}
function duration(s: number | null): string {
  if (s === null || s === undefined) return "–";
  const m = Math.floor(s / 60);
  return `${m}:${String(Math.round(s % 60)).padStart(2, "0")}`;
}

// updates without a manual refresh: every 15 s while visible, and when the window regains focus
let poll: ReturnType<typeof setInterval> | undefined;
const onFocus = () => void loadGradebook();
const onVisible = () => {
  if (document.visibilityState === "visible") void loadGradebook();
};

// --- settings ----------------------------------------------------------------------------------
const form = reactive({ settings: settingsForm(null) });
const policy = reactive({
  release_policy: "after_release" as Acc.ReleasePolicy,
  counting: "best" as Acc.Counting,
  max_attempts: "",
  opens_at: "",
  closes_at: "",
});
const settingErrs = useFormErrors([
  ...SETTING_FIELDS.map((f) => f.field),
  "release_policy",
  "counting",
  "max_attempts",
  "opens_at",
  "closes_at",
]);
const liveErrors = computed(() => validateSettings(form.settings));
// the physics-check panel (MuJoCo replay, never graded) is shown unless the class hides it
const physicsCheck = ref(true);
const saved = ref(false);
const localInput = (iso: string | null) => {
  if (!iso) return "";
  const d = new Date(iso);
  const p = (n: number) => String(n).padStart(2, "0");
  return `${d.getFullYear()}-${p(d.getMonth() + 1)}-${p(d.getDate())}T${p(d.getHours())}:${p(d.getMinutes())}`;
};
function policyOf(c: Acc.ClassView) {
  return {
    release_policy: c.release_policy,
    counting: c.counting,
    max_attempts: c.max_attempts === null ? "" : String(c.max_attempts),
    opens_at: localInput(c.opens_at),
    closes_at: localInput(c.closes_at),
  };
}
function errorsOf(field: string): string[] {
  const live = liveErrors.value.filter((e) => e.field === field).map(bi);
  // the server names a setting `settings.gait.mu`
  return [...live, ...settingErrs.of(field), ...settingErrs.of(`settings.${field}`)];
}
function specDefault(f: (typeof SETTING_FIELDS)[number]): string {
  return f.specDefault === null ? t("teacher.fromLegs") : String(f.specDefault);
}
async function saveSettings() {
  saved.value = false;
  settingErrs.clear();
  if (liveErrors.value.length) return;
  const toIso = (v: string) => (v ? new Date(v).toISOString() : null);
  try {
    cls.value = await Acc.updateClass(code.value, {
      settings: { ...settingsBody(form.settings), ...(physicsCheck.value ? {} : { physics_check: false }) },
      release_policy: policy.release_policy,
      counting: policy.counting,
      max_attempts: policy.max_attempts.trim() === "" ? null : Number(policy.max_attempts),
      opens_at: toIso(policy.opens_at),
      closes_at: toIso(policy.closes_at),
    });
    saved.value = true;
    void loadGradebook();
  } catch (e) {
    settingErrs.set(e);
  }
}

// --- students and roster ---------------------------------------------------------------------------
const students = ref<Acc.StudentRow[]>([]);
const roster = ref("");
const rosterAnswer = ref<Acc.RosterAnswer | null>(null);
const rosterErrs = useFormErrors([]);
const resetDone = ref<{ student_number: string; claim_code: string } | null>(null);
async function loadStudents() {
  try {
    students.value = await Acc.classStudents(code.value);
  } catch (e) {
    rosterErrs.set(e);
  }
}
// every attempt of one student (abandoned ones included): the teacher opens any of them
const attemptsOf = ref<{ number: string; rows: Acc.AttemptSummary[] } | null>(null);
async function showAttempts(number: string) {
  try {
    attemptsOf.value = { number, rows: await Acc.classAttempts(code.value, number) };
  } catch (e) {
    rosterErrs.set(e);
  }
}
async function readFile(ev: Event) {
  const f = (ev.target as HTMLInputElement).files?.[0];
  if (f) roster.value = await f.text();
}
async function importRoster() {
  rosterErrs.clear();
  rosterAnswer.value = null;
  try {
    rosterAnswer.value = await Acc.importRoster(code.value, roster.value);
    await loadStudents();
  } catch (e) {
    rosterErrs.set(e);
  }
}
async function resetPassword(number: string) {
  rosterErrs.clear();
  try {
    resetDone.value = await Acc.resetStudentPassword(code.value, number);
    await loadStudents();
  } catch (e) {
    rosterErrs.set(e);
  }
}

// --- audit ---------------------------------------------------------------------------------------
const audit = ref<Acc.AuditEvent[]>([]);
async function loadAudit() {
  try {
    audit.value = await Acc.auditList(`class_code=${encodeURIComponent(code.value)}`);
  } catch (e) {
    top.set(e);
  }
}

watch(tab, (v) => {
  if (v === "students") void loadStudents();
  if (v === "audit") void loadAudit();
  if (v === "gradebook") void loadGradebook();
});

onMounted(async () => {
  await loadClass();
  await loadGradebook();
  poll = setInterval(() => {
    if (document.visibilityState === "visible" && tab.value === "gradebook") void loadGradebook();
  }, 15_000);
  window.addEventListener("focus", onFocus);
  document.addEventListener("visibilitychange", onVisible);
});
onBeforeUnmount(() => {
  clearInterval(poll);
  clearTimeout(searchTimer);
  window.removeEventListener("focus", onFocus);
  document.removeEventListener("visibilitychange", onVisible);
});
</script>

<template>
  <main data-testid="class-page">
    <p>
      <a href="/teacher" @click.prevent="navigate({ name: 'teacher' })">← {{ $t("teacher.back") }}</a>
    </p>
    <p v-for="m in top.general.value" :key="m" class="error banner" role="alert" data-testid="class-error">{{ m }}</p>
    <template v-if="cls">
      <h2 data-testid="class-title">{{ cls.name }} · {{ cls.code }}</h2>
      <div class="row card">
        <span
          >{{ $t("teacher.joinCode") }}: <b data-testid="join-code">{{ cls.join_code }}</b></span
        >
        <button type="button" data-testid="btn-new-join-code" @click="newJoin">{{ $t("teacher.newJoinCode") }}</button>
        <span data-testid="enrolment-state">{{
          cls.enrolment_open ? $t("teacher.enrolmentOpen") : $t("teacher.enrolmentClosed")
        }}</span>
        <button type="button" data-testid="btn-toggle-enrolment" @click="toggleEnrolment">
          {{ cls.enrolment_open ? $t("teacher.closeEnrolment") : $t("teacher.openEnrolment") }}
        </button>
        <span data-testid="release-state">
          {{ $t(`teacher.policy.${cls.release_policy}`) }} ·
          {{ cls.released_at ? $t("teacher.released", { at: when(cls.released_at) }) : $t("teacher.notReleased") }}
        </span>
        <button type="button" class="primary" data-testid="btn-release" :disabled="!!cls.released_at" @click="release">
          {{ $t("teacher.release") }}
        </button>
      </div>
      <TabList
        v-model="tab"
        class="tabs"
        :tabs="TABS.map((k) => ({ id: k, label: $t(`teacher.tabs.${k}`) }))"
        :testid="(k) => `tab-${k}`"
      />

      <!-- gradebook -->
      <section v-if="tab === 'gradebook'" data-testid="gradebook">
        <div class="row">
          <input
            v-model="query.q"
            :placeholder="$t('teacher.gradebook.search')"
            :aria-label="$t('teacher.gradebook.search')"
            data-testid="gradebook-search"
          />
          <label>
            {{ $t("teacher.gradebook.status") }}
            <select v-model="query.status" data-testid="gradebook-status" @change="query.page = 1">
              <option value="">{{ $t("teacher.gradebook.any") }}</option>
              <option v-for="s in RUN_FILTERS" :key="s" :value="s">{{ $t(`teacher.gradebook.${s}`) }}</option>
            </select>
          </label>
          <a class="button" :href="exportHref('csv')" download data-testid="export-csv">{{
            $t("teacher.gradebook.exportCsv")
          }}</a>
          <a class="button" :href="exportHref('xlsx')" download data-testid="export-xlsx">{{
            $t("teacher.gradebook.exportXlsx")
          }}</a>
          <small class="muted" v-if="updatedAt" data-testid="gradebook-updated">{{
            $t("teacher.gradebook.updated", { time: updatedAt.toLocaleTimeString(locale) })
          }}</small>
        </div>
        <p v-for="m in bookErrs.general.value" :key="m" class="error" role="alert">{{ m }}</p>
        <p v-if="book && !book.rows.length" class="muted" data-testid="gradebook-empty">
          {{ $t("teacher.gradebook.empty") }}
        </p>
        <table v-if="book && book.rows.length" class="grid" data-testid="gradebook-table">
          <thead>
            <tr>
              <th
                v-for="c in COLUMNS"
                :key="c.sort"
                :aria-sort="query.sort === c.sort ? (query.order === 'asc' ? 'ascending' : 'descending') : 'none'"
              >
                <button type="button" class="link" :data-testid="`sort-${c.sort}`" @click="sort(c.sort)">
                  {{ $t(c.label) }}{{ query.sort === c.sort ? (query.order === "asc" ? " ▲" : " ▼") : "" }}
                </button>
              </th>
              <th v-for="q in book.questions" :key="`q${q}`">Q{{ q }}</th>
              <th></th>
            </tr>
          </thead>
          <tbody>
            <tr v-for="r in book.rows" :key="r.student_number" :data-testid="`gb-row-${r.student_number}`">
              <td>{{ r.student_number }}</td>
              <td data-testid="gb-name">{{ r.name }}</td>
              <td>{{ r.attempts }}</td>
              <td data-testid="gb-grade">{{ fmt(r.grade) }}</td>
              <td data-testid="gb-quiz">{{ fmt(r.quiz_points) }}</td>
              <td>{{ fmt(r.s_bar, 3) }}</td>
              <td>{{ fmt(r.stability_points) }}</td>
              <td data-testid="gb-last-run">{{ lastRunText(r.last_run) }}</td>
              <td>{{ duration(r.time_used_s) }}</td>
              <td v-for="q in book.questions" :key="`q${q}`">
                {{ fmt(r.question_points.find((p) => p.position === q)?.points) }}
              </td>
              <td>
                <button
                  v-if="r.counted_attempt_id"
                  type="button"
                  :data-testid="`gb-open-${r.student_number}`"
                  @click="navigate({ name: 'teacherAttempt', id: r.counted_attempt_id })"
                >
                  {{ $t("teacher.gradebook.open") }}
                </button>
              </td>
            </tr>
          </tbody>
        </table>
        <div v-if="book" class="row">
          <span data-testid="gradebook-total">{{ $t("teacher.gradebook.total", { n: book.total }) }}</span>
          <button type="button" :disabled="query.page <= 1" data-testid="gradebook-prev" @click="query.page -= 1">
            {{ $t("teacher.gradebook.prev") }}
          </button>
          <span data-testid="gradebook-page">{{ $t("teacher.gradebook.page", { page: book.page, pages }) }}</span>
          <button type="button" :disabled="query.page >= pages" data-testid="gradebook-next" @click="query.page += 1">
            {{ $t("teacher.gradebook.next") }}
          </button>
        </div>
      </section>

      <!-- settings -->
      <section v-if="tab === 'settings'" data-testid="settings">
        <form @submit.prevent="saveSettings">
          <table class="grid settings-table">
            <thead>
              <tr>
                <th>{{ $t("teacher.setting") }}</th>
                <th>{{ $t("teacher.value") }}</th>
                <th>{{ $t("teacher.range") }}</th>
                <th>{{ $t("teacher.specDefault") }}</th>
              </tr>
            </thead>
            <tbody>
              <tr>
                <th>{{ $t("teacher.policy.release_policy") }}</th>
                <td>
                  <select v-model="policy.release_policy" data-testid="setting-release_policy">
                    <option v-for="p in ['after_each_question', 'after_finish', 'after_release']" :key="p" :value="p">
                      {{ $t(`teacher.policy.${p}`) }}
                    </option>
                  </select>
                  <small v-for="m in settingErrs.of('release_policy')" :key="m" class="error">{{ m }}</small>
                </td>
                <td>–</td>
                <td>{{ $t("teacher.policy.after_release") }}</td>
              </tr>
              <tr>
                <th>{{ $t("teacher.policy.counting") }}</th>
                <td>
                  <select v-model="policy.counting" data-testid="setting-counting">
                    <option v-for="p in ['first_completed', 'best', 'last']" :key="p" :value="p">
                      {{ $t(`teacher.policy.${p}`) }}
                    </option>
                  </select>
                </td>
                <td>–</td>
                <td>{{ $t("teacher.policy.best") }}</td>
              </tr>
              <tr>
                <th>{{ $t("teacher.policy.max_attempts") }}</th>
                <td>
                  <input
                    v-model="policy.max_attempts"
                    inputmode="numeric"
                    :placeholder="$t('teacher.policy.unlimited')"
                    data-testid="setting-max_attempts"
                  />
                  <small
                    v-for="m in settingErrs.of('max_attempts')"
                    :key="m"
                    class="error"
                    data-testid="setting-error-max_attempts"
                    >{{ m }}</small
                  >
                </td>
                <td>1 – 100</td>
                <td>{{ $t("teacher.policy.unlimited") }}</td>
              </tr>
              <tr v-for="k in ['opens_at', 'closes_at'] as const" :key="k">
                <th>{{ $t(`teacher.policy.${k}`) }}</th>
                <td>
                  <input v-model="policy[k]" type="datetime-local" :data-testid="`setting-${k}`" />
                  <small v-for="m in settingErrs.of(k)" :key="m" class="error" :data-testid="`setting-error-${k}`">{{
                    m
                  }}</small>
                </td>
                <td>–</td>
                <td>{{ $t("teacher.policy.noLimit") }}</td>
              </tr>
              <tr>
                <th>{{ $t("teacher.physicsCheck") }} <small class="muted">physics_check</small></th>
                <td>
                  <label
                    ><input v-model="physicsCheck" type="checkbox" data-testid="setting-physics_check" />
                    {{ $t("teacher.physicsCheckShown") }}</label
                  >
                </td>
                <td>–</td>
                <td>{{ $t("teacher.physicsCheckShown") }}</td>
              </tr>
              <tr v-for="f in SETTING_FIELDS" :key="f.field">
                <th>
                  {{ $t(`teacher.fields.${tid(f.field)}`) }} <small class="muted">{{ f.field }}</small>
                </th>
                <td>
                  <input
                    v-model="form.settings[f.field]"
                    inputmode="decimal"
                    :placeholder="$t('teacher.emptyKeeps')"
                    :data-testid="`setting-${tid(f.field)}`"
                    :aria-invalid="errorsOf(f.field).length > 0"
                  />
                  <small
                    v-for="m in errorsOf(f.field)"
                    :key="m"
                    class="error"
                    role="alert"
                    :data-testid="`setting-error-${tid(f.field)}`"
                    >{{ m }}</small
                  >
                </td>
                <td>{{ rangeText(f.range) }}</td>
                <td :data-testid="`setting-default-${tid(f.field)}`">{{ specDefault(f) }}</td>
              </tr>
            </tbody>
          </table>
          <p v-for="m in settingErrs.general.value" :key="m" class="error" role="alert">{{ m }}</p>
          <button type="submit" class="primary" data-testid="btn-save-settings">
            {{ $t("teacher.saveSettings") }}
          </button>
          <span v-if="saved" data-testid="settings-saved">{{ $t("teacher.saved") }}</span>
        </form>
      </section>

      <!-- students and roster -->
      <section v-if="tab === 'students'" data-testid="students">
        <p v-if="resetDone" class="banner" data-testid="reset-done">
          {{ $t("teacher.resetDone", { number: resetDone.student_number, code: resetDone.claim_code }) }}
        </p>
        <table v-if="students.length" class="grid" data-testid="students-table">
          <thead>
            <tr>
              <th>{{ $t("teacher.gradebook.number") }}</th>
              <th>{{ $t("teacher.gradebook.name") }}</th>
              <th>{{ $t("acc.username") }}</th>
              <th>{{ $t("teacher.gradebook.attempts") }}</th>
              <th></th>
              <th></th>
            </tr>
          </thead>
          <tbody>
            <tr v-for="s in students" :key="s.student_number" :data-testid="`student-row-${s.student_number}`">
              <td>{{ s.student_number }}</td>
              <td>{{ s.name }}</td>
              <td>{{ s.username }}</td>
              <td>
                <button
                  type="button"
                  class="link"
                  :disabled="!s.attempts"
                  :data-testid="`attempts-of-${s.student_number}`"
                  @click="showAttempts(s.student_number)"
                >
                  {{ s.attempts }}
                </button>
              </td>
              <td>{{ s.claimed ? $t("teacher.claimed") : $t("teacher.unclaimed") }}</td>
              <td>
                <button
                  type="button"
                  :data-testid="`reset-${s.student_number}`"
                  @click="resetPassword(s.student_number)"
                >
                  {{ $t("teacher.reset") }}
                </button>
              </td>
            </tr>
          </tbody>
        </table>
        <template v-if="attemptsOf">
          <h3>{{ $t("teacher.attemptsOf", { number: attemptsOf.number }) }}</h3>
          <table class="grid" data-testid="student-attempts">
            <tr v-for="a in attemptsOf.rows" :key="a.attempt_id" :data-testid="`class-attempt-${a.attempt_id}`">
              <td>{{ when(a.created_at) }}</td>
              <td>{{ $t(`acc.status.${a.status}`) }}</td>
              <td>{{ $t("acc.stepOf", { n: Math.min(a.next_step, 13) }) }}</td>
              <td>{{ fmt(a.grade) }}</td>
              <td>
                <button
                  type="button"
                  :data-testid="`open-class-attempt-${a.attempt_id}`"
                  @click="navigate({ name: 'teacherAttempt', id: a.attempt_id })"
                >
                  {{ $t("teacher.gradebook.open") }}
                </button>
              </td>
            </tr>
          </table>
        </template>
        <h3>{{ $t("teacher.roster.heading") }}</h3>
        <textarea
          v-model="roster"
          rows="6"
          cols="50"
          :placeholder="$t('teacher.roster.placeholder')"
          data-testid="roster-text"
        ></textarea>
        <div class="row">
          <label
            >{{ $t("teacher.roster.file") }}
            <input type="file" accept=".csv,text/csv" data-testid="roster-file" @change="readFile"
          /></label>
          <button
            type="button"
            class="primary"
            :disabled="!roster.trim()"
            data-testid="btn-import-roster"
            @click="importRoster"
          >
            {{ $t("teacher.roster.submit") }}
          </button>
        </div>
        <p
          v-for="m in rosterErrs.errors.value"
          :key="m.field + m.message"
          class="error"
          role="alert"
          data-testid="roster-error"
        >
          {{ bi(m) }}
        </p>
        <template v-if="rosterAnswer">
          <p>{{ $t("teacher.roster.result") }}</p>
          <table class="grid" data-testid="roster-result">
            <tr
              v-for="r in rosterAnswer.students"
              :key="r.student_number"
              :data-testid="`roster-row-${r.student_number}`"
            >
              <td>{{ r.student_number }}</td>
              <td>{{ r.name }}</td>
              <td>{{ $t(`teacher.roster.${r.status}`) }}</td>
              <td>
                <code :data-testid="`claim-code-${r.student_number}`">{{ r.claim_code ?? "" }}</code>
              </td>
            </tr>
          </table>
        </template>
      </section>

      <!-- audit -->
      <section v-if="tab === 'audit'" data-testid="audit">
        <p v-if="!audit.length" class="muted">{{ $t("teacher.audit.empty") }}</p>
        <table v-else class="grid" data-testid="audit-table">
          <thead>
            <tr>
              <th>{{ $t("teacher.audit.at") }}</th>
              <th>{{ $t("teacher.audit.actor") }}</th>
              <th>{{ $t("teacher.audit.action") }}</th>
              <th>{{ $t("teacher.audit.target") }}</th>
              <th>{{ $t("teacher.audit.details") }}</th>
            </tr>
          </thead>
          <tbody>
            <tr v-for="a in audit" :key="a.id">
              <td>{{ when(a.at) }}</td>
              <td>{{ a.actor }}</td>
              <td>{{ a.action }}</td>
              <td>{{ a.target ?? "" }}</td>
              <td>
                <code>{{ a.details ? JSON.stringify(a.details) : "" }}</code>
              </td>
            </tr>
          </tbody>
        </table>
      </section>

      <!-- the design explorer for a design of the class, at any time -->
      <TeacherExplorer v-if="tab === 'explorer'" :code="cls.code" />
    </template>
  </main>
</template>
