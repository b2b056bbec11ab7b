// The shared state of one experiment (plain Vue reactivity): the design being edited, the step
// state, the attempt, the latest result, the questions and their feedback.
import { computed, reactive, watch } from "vue";
import * as API from "../api";
import { defaultDocument, requestDocument, type InputDocument } from "../model/document";
import { type ResultDoc } from "../model/result";
import {
  advance,
  afterRun,
  designChanged,
  goTo,
  initialStepState,
  STEP_IDS,
  sendBack,
  sendBackStep,
  stepNumber,
  type StepId,
  type StepState,
} from "../model/steps";
import { errorsByField, STEP_FIELDS, validateDocument, type FieldError } from "../model/validate";
import {
  doneSteps,
  loadAttemptToken,
  loadDraft,
  resumeDocument,
  resumeStep,
  saveAttemptToken,
  saveDraft,
  STEP_KEYS,
} from "../model/resume";
import { navigate, route } from "../router";

/** Server-side timeseries decimation the screens need: 80 s at 0.01 s -> 801 samples at stride 10. */
export const PLOT_STRIDE = 10;

export interface ExperimentState {
  doc: InputDocument;
  steps: StepState;
  student: { name: string; number: string };
  /** The class of the logged-in student (their attempts are graded there), null for a guest. */
  enrolledClass: string | null;
  attempt: API.AttemptInfo | null;
  result: ResultDoc | null;
  serverErrors: FieldError[];
  questions: API.Question[];
  attemptState: API.AttemptState | null;
  finished: API.AttemptState | null;
  busy: boolean;
  busyLabel: string;
  error: { message: string; message_en: string } | null;
  shareCode: string | null;
  /** The run that sent the student back (fall or unreachable), shown on the design steps. */
  lastStop: ResultDoc | null;
  /** Where the server sends the student after the last run, and its hint (the run's `return_to`). */
  returnTo: ReturnTo | null;
  /** The attempt is being rebuilt from the server (after a reload). */
  resuming: boolean;
}

/** One piece of advice of a hint: its text and the design step that owns its input (null: the teacher's). */
export type HintAdvice = API.HintAdvice;
/** The server's hint after a fall or an unreachable plan (src/quadlab/assessment/hints.py). */
export type RunHint = API.RunHint;
/** `return_to` of a run or an attempt: the step the student goes back to, why, and the hint. */
export type ReturnTo = API.ReturnTo;

export const state = reactive<ExperimentState>({
  doc: defaultDocument(),
  steps: initialStepState(),
  student: { name: "", number: "" },
  enrolledClass: null,
  attempt: null,
  result: null,
  serverErrors: [],
  questions: [],
  attemptState: null,
  finished: null,
  busy: false,
  busyLabel: "",
  error: null,
  shareCode: null,
  lastStop: null,
  returnTo: null,
  resuming: false,
});

/** A guest's student number: digits, letters and hyphens, at least one digit ("abc" is no number). */
export function studentNumberOk(n: string): boolean {
  const t = n.trim();
  return /^[A-Za-z0-9-]{1,32}$/.test(t) && /\d/.test(t);
}

/** Live errors of the design, and the server's by field (both shown next to the field). */
export const liveErrors = computed(() => validateDocument(state.doc));
export const errorMap = computed(() => errorsByField([...liveErrors.value, ...state.serverErrors]));

export function stepErrors(step: StepId): FieldError[] {
  const owns = STEP_FIELDS[step];
  return owns ? [...liveErrors.value, ...state.serverErrors].filter((e) => owns(e.field)) : [];
}

// Any design change invalidates the result and the server's errors.
let lastDoc = JSON.stringify(state.doc);
watch(
  () => state.doc,
  (doc) => {
    const now = JSON.stringify(doc);
    if (now === lastDoc) return;
    lastDoc = now;
    if (state.attempt) saveDraft(localStorage, state.attempt.id, doc);
    state.serverErrors = [];
    if (state.result) {
      state.result = null;
      state.steps = designChanged(state.steps);
    }
  },
  { deep: true },
);

/** Run `fn` showing the progress overlay if it takes longer than half a second. */
export async function withBusy<T>(label: string, fn: () => Promise<T>): Promise<T | undefined> {
  const timer = setTimeout(() => {
    state.busy = true;
    state.busyLabel = label;
  }, 500);
  state.error = null;
  try {
    return await fn();
  } catch (e) {
    if (e instanceof API.ApiError) state.error = { message: e.message, message_en: e.message_en };
    else state.error = { message: `请求失败：${String(e)}`, message_en: `The request failed: ${String(e)}` };
    return undefined;
  } finally {
    clearTimeout(timer);
    state.busy = false;
  }
}

/** The inputs each step saves on the server (the design keys it owns). */
export function stepInputs(step: StepId): Record<string, unknown> {
  if (step === "intro") return { student_name: state.student.name, student_number: state.student.number };
  // the keys of the server's step table (s_ref and rel_tol are the class's or SPEC's, never the
  // student's); `g_mps2` only for a custom environment, as in the simulated document
  const doc = requestDocument(state.doc, 1);
  return Object.fromEntries((STEP_KEYS[step] ?? []).map((k) => [k, doc[k]]));
}

async function ensureAttempt(): Promise<void> {
  if (state.attempt || !state.student.name.trim() || !state.student.number.trim()) return;
  if (!state.enrolledClass && !studentNumberOk(state.student.number)) return;
  // an enrolled student's attempt belongs to their class (the server takes name and number from
  // the account); a guest's carries what was typed and no class
  const a = await API.createAttempt(
    state.enrolledClass
      ? { class_code: state.enrolledClass }
      : { student_name: state.student.name.trim(), student_number: state.student.number.trim(), class_code: null },
  );
  state.attempt = { id: a.id, token: a.token };
  if (a.token) saveAttemptToken(localStorage, a.id, a.token);
  state.attemptState = a.state;
  applyTeacherSettings(a.state.teacher_settings as Record<string, unknown>);
  saveDraft(localStorage, a.id, state.doc);
}

/** A class's teacher settings replace the gait, Δt and s_ref of the design (read-only for students). */
function applyTeacherSettings(ts: Record<string, unknown> | undefined): void {
  if (!ts) return;
  if (ts.gait && typeof ts.gait === "object") Object.assign(state.doc.gait, ts.gait);
  if (typeof ts.dt_s === "number") state.doc.dt_s = ts.dt_s;
  if (typeof ts.s_ref === "number") state.doc.s_ref = ts.s_ref;
}

/** Record on the server that a step was opened (its start time); best effort. */
export async function markOpened(step: StepId): Promise<void> {
  if (!state.attempt) return;
  // a step beyond the server's next step is refused (409): not asked (the browser would log the refusal)
  const reached = state.attemptState?.next_step;
  if (typeof reached === "number" && stepNumber(step) > reached) return;
  try {
    await API.openStep(state.attempt, stepNumber(step));
  } catch {
    /* an attempt that cannot open this step yet is refused by the server; the UI already blocks it */
  }
}

/**
 * Save the current step on the server (when in an attempt) and move on. Leaving the gait step
 * simulates the design (POST /api/simulations) for the masses and kinematics screens; leaving the
 * kinematics step runs it as the attempt's recorded run (POST /api/attempts/{id}/runs), whose
 * status decides: a fall or an unreachable plan opens the result step with the reason.
 */
let saving = false;

export async function saveAndNext(): Promise<void> {
  const step = state.steps.current;
  if (saving || stepErrors(step).length) return; // a second click while saving is ignored
  saving = true;
  try {
    await saveAndNextOnce(step);
  } finally {
    saving = false;
  }
}

async function saveAndNextOnce(step: StepId): Promise<void> {
  const ok = await withBusy("save", async () => {
    if (step === "intro") await ensureAttempt();
    // a finished attempt refuses every save (E_FINISHED): what it recorded stands, the student goes on
    if (state.attempt && !state.finished) {
      const saved = await API.saveStep(state.attempt, stepNumber(step), stepInputs(step), stepResult(step));
      // the server's step record is the judge: a changed design sends the student through the
      // following steps again (its next_step), as a fall does
      if (Array.isArray(saved?.steps)) {
        state.attemptState = saved;
        state.steps = { ...state.steps, done: doneSteps(saved.steps) };
      }
    }
    // the server issues a step's questions once the student reaches it (GET …/questions)
    const reached = state.attemptState?.next_step ?? 0;
    if (step !== "gait" && step !== "kinematics" && state.attempt && reached >= stepNumber("masses"))
      await refreshQuestions();
    if (step === "gait") return simulatePreview();
    if (step === "kinematics") return recordRun();
    if (step === "result" && state.attempt && !state.finished) {
      state.finished = await API.finishAttempt(state.attempt);
      // finishing may release the references and points (a guest's, or the class's after_finish)
      await refreshQuestions();
    }
    return true;
  });
  if (!ok || state.steps.current !== step) return;
  if (step === "gait" && state.result) {
    state.steps = advance({ ...state.steps, runStatus: state.result.status });
    return;
  }
  if (step === "kinematics" && state.result && state.result.status !== "completed") {
    state.steps = afterRun({ ...state.steps, done: [...state.steps.done, "kinematics"] }, state.result.status);
    return;
  }
  state.steps = advance(state.steps);
}

/** What a step records as its result (the ilab-x rule: each step's result is recorded). */
function stepResult(step: StepId): Record<string, unknown> | null {
  const r = state.result;
  const answered = state.questions
    .filter((q) => q.step === step && q.submitted)
    .map((q) => ({ id: q.id, points: q.points }));
  if (step === "masses" && r) return { masses_kg: r.summary.masses_kg ?? null, answered };
  if (step === "kinematics" && r)
    return { initial_body_center_mm: r.summary.initial?.body_center_mm ?? null, answered };
  if (step === "walk" && r) return { status: r.status };
  if ((step === "stability" || step === "dynamics") && r) return { s_bar: r.summary.s_bar, answered };
  return null;
}

function showErrors(errors: FieldError[]): void {
  state.serverErrors = errors;
  const first = errors.map((e) => Object.entries(STEP_FIELDS).find(([, owns]) => owns(e.field))?.[0]).find(Boolean);
  if (first) state.steps = goTo(state.steps, first as StepId);
}

/** POST /api/simulations for the current design (not recorded). */
export async function simulatePreview(): Promise<boolean> {
  const out = await API.simulate(requestDocument(state.doc, PLOT_STRIDE));
  if ("errors" in out) {
    showErrors(out.errors);
    return false;
  }
  state.result = out.result;
  lastDoc = JSON.stringify(state.doc);
  if (state.attempt) await refreshQuestions();
  return true;
}

/** The attempt's recorded run of its saved design (without an attempt, the preview stands). */
export async function recordRun(): Promise<boolean> {
  if (!state.attempt) return state.result !== null;
  const out = await API.runAttempt(state.attempt, PLOT_STRIDE);
  if ("errors" in out) {
    showErrors(out.errors);
    return false;
  }
  state.result = out.result;
  state.returnTo = failedRun(out.return_to);
  // a failed run moved the server's next step back to the step it sends the student to
  if (state.returnTo && state.attemptState) {
    state.attemptState = {
      ...state.attemptState,
      next_step: Math.min(state.attemptState.next_step, state.returnTo.step),
    };
  }
  if (out.result.status === "completed") state.lastStop = null;
  lastDoc = JSON.stringify(state.doc);
  await refreshQuestions();
  return true;
}

/** A `return_to` that comes from a failed run (a design change also sets one: not a failed run). */
function failedRun(rt: ReturnTo | null | undefined): ReturnTo | null {
  return rt && (rt.reason === "fell" || rt.reason === "unreachable") ? rt : null;
}

/** The step a failed run sends the student back to: the server's (`return_to.step`), else the local rule. */
export function returnStep(): StepId | null {
  const n = state.returnTo?.step;
  if (n && STEP_IDS[n - 1]) return STEP_IDS[n - 1];
  return state.steps.runStatus ? sendBackStep(state.steps.runStatus) : null;
}

export async function refreshQuestions(): Promise<void> {
  if (!state.attempt) return;
  state.questions = await API.listQuestions(state.attempt);
}

export async function submitAnswer(qid: string, answer: number | string): Promise<void> {
  if (!state.attempt) return;
  const res = await withBusy("answer", () => API.answerQuestion(state.attempt!, qid, answer));
  if (!res) return;
  state.questions = state.questions.map((q) => (q.id === qid ? { ...q, ...res } : q));
}

/** Quiz points earned so far (from the server's feedback). */
export const quizPoints = computed(() => state.questions.reduce((s, q) => s + (q.points ?? 0), 0));

export function back(): void {
  const i = stepNumber(state.steps.current) - 2;
  if (i >= 0) open(STEP_IDS[i]);
}

export function open(step: StepId): void {
  state.steps = goTo(state.steps, step);
}

/** After a fall or an unreachable plan: back to the step that must change. */
export function goBackAfterRun(): void {
  state.lastStop = state.result;
  state.steps = sendBack(state.steps, returnStep() ?? undefined);
  state.result = null;
}

export async function finish(): Promise<void> {
  if (!state.attempt) return;
  const out = await withBusy("finish", async () => {
    await API.saveStep(state.attempt!, stepNumber("result"), {}, { quiz_points: quizPoints.value });
    return API.finishAttempt(state.attempt!);
  });
  if (out) {
    state.finished = out;
    await withBusy("load", refreshQuestions);
  }
}

export async function share(): Promise<void> {
  const out = await withBusy("share", () => API.shareDesign(state.doc));
  if (out) state.shareCode = out.code;
}

export async function loadShared(code: string): Promise<boolean> {
  const out = await withBusy("load", () => API.loadDesign(code.trim()));
  if (!out) return false;
  // a shared design may carry only part of the gait (e.g. T_su, T_sw): the rest keeps its defaults
  const base = defaultDocument();
  const gait = { ...base.gait, ...((out.design as Partial<InputDocument>).gait ?? {}) };
  state.doc = { ...base, ...out.design, gait, timeseries_stride: 1 };
  return true;
}

// --- the attempt in the URL ------------------------------------------------------------------------

/** Start afresh (a new attempt on the introduction), keeping the logged-in student's identity. */
export function newExperiment(): void {
  const keep = { student: { ...state.student }, enrolledClass: state.enrolledClass };
  resetForTests();
  lastDoc = JSON.stringify(state.doc);
  Object.assign(state, keep);
  if (!state.enrolledClass) state.student = { name: "", number: "" };
}

/**
 * Rebuild the experiment of attempt `id` from the server (GET /api/attempts/{id}): the saved
 * design (and this browser's draft of the steps not saved yet), the steps done, the questions and
 * their answers, the preview of the saved design; then open `step` if it may be opened.
 */
export async function resumeAttempt(id: string, step: number | null): Promise<boolean> {
  state.resuming = true;
  try {
    const ok = await withBusy("load", async () => {
      const info: API.AttemptInfo = { id, token: loadAttemptToken(localStorage, id) };
      const s = await API.getAttempt(info);
      resetForTests();
      state.attempt = info;
      state.attemptState = s;
      state.finished = s.status === "finished" ? s : null;
      state.student = { name: s.student_name, number: s.student_number };
      state.enrolledClass = s.class_code ?? null;
      const done = doneSteps(s.steps);
      const doc = resumeDocument(s.design as Record<string, unknown>, done, loadDraft(localStorage, id));
      lastDoc = JSON.stringify(doc);
      state.doc = doc;
      applyTeacherSettings(s.teacher_settings as Record<string, unknown>);
      lastDoc = JSON.stringify(state.doc);
      state.steps = { current: "intro", done, runStatus: null };
      state.returnTo = failedRun(s.return_to);
      if (done.includes("gait")) {
        const out = await API.simulate(requestDocument(state.doc, PLOT_STRIDE));
        if ("result" in out) {
          if (s.return_to) state.lastStop = out.result;
          else {
            state.result = out.result;
            state.steps = { ...state.steps, runStatus: out.result.status };
          }
        }
      }
      if (s.next_step >= stepNumber("masses")) state.questions = await API.listQuestions(info);
      state.steps = { ...state.steps, current: resumeStep(step, state.steps, s.next_step) };
      return true;
    });
    if (ok === true) navigate({ name: "attempt", id, step: stepNumber(state.steps.current) }, true);
    return ok === true;
  } finally {
    state.resuming = false;
  }
}

// The URL follows the attempt and its step (a new history entry per step, so Back goes back a
// step); Back/Forward and a typed URL move the experiment.
watch(
  () => [state.attempt?.id, state.steps.current] as const,
  ([id, current], old) => {
    if (!id || state.resuming) return;
    const r = route.value;
    const want = { name: "attempt" as const, id, step: stepNumber(current) };
    if (r.name === "attempt" && r.id === want.id && r.step === want.step) return;
    navigate(want, !old?.[0] || r.name !== "attempt" || r.id !== id);
  },
);

/** The route asked for another step of the current attempt (Back/Forward): open it if allowed. */
export function followRoute(stepNo: number): void {
  const want = STEP_IDS[stepNo - 1];
  if (!want || want === state.steps.current) return;
  const moved = goTo(state.steps, want);
  state.steps = moved;
  if (moved.current !== want)
    navigate({ name: "attempt", id: state.attempt!.id, step: stepNumber(moved.current) }, true);
}

export function resetForTests(): void {
  Object.assign(state, {
    doc: defaultDocument(),
    steps: initialStepState(),
    attempt: null,
    result: null,
    serverErrors: [],
    questions: [],
    attemptState: null,
    finished: null,
    busy: false,
    error: null,
    shareCode: null,
    lastStop: null,
    returnTo: null,
  });
}
