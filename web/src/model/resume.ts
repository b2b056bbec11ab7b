// Rebuilding the experiment from the server's attempt state (GET /api/attempts/{id}) after a
// reload, Back, a reopened tab or another computer; and the guest's attempt tokens kept in the
// browser's storage. Pure functions over plain data.
import { completeDocument, type InputBody, type InputDocument } from "./document";
import { STEPS } from "./generated/steps";
import { canOpen, STEP_IDS, type StepId, type StepState } from "./steps";

/** The design keys each input step owns (what PUT …/steps/n carries): the server's step table. */
export const STEP_KEYS: Partial<Record<StepId, (keyof InputDocument)[]>> = Object.fromEntries(
  STEPS.filter((s) => s.owns.length > 0).map((s) => [s.id, [...s.owns]]),
);

export interface ServerStep {
  number: number;
  done: boolean;
}

/** The steps the server counts as done (every step before its next_step). */
export function doneSteps(steps: ServerStep[]): StepId[] {
  return steps.filter((s) => s.done && s.number >= 1 && s.number <= STEP_IDS.length).map((s) => STEP_IDS[s.number - 1]);
}

/**
 * The design to edit: the server's saved design for the steps it has, and for the design steps not
 * saved yet the draft this browser kept (what was typed before the reload), else the defaults.
 */
export function resumeDocument(
  server: Record<string, unknown> | null | undefined,
  done: StepId[],
  draft?: InputDocument | null,
): InputDocument {
  const src = server ?? {};
  const picked: Record<string, unknown> = {};
  for (const [step, keys] of Object.entries(STEP_KEYS) as [StepId, (keyof InputDocument)[]][]) {
    for (const k of keys) {
      const fromDraft = !done.includes(step) && draft && draft[k] !== undefined;
      const v = fromDraft ? draft![k] : src[k];
      if (v !== undefined && v !== null) picked[k] = v;
    }
  }
  // what neither has keeps the defaults (gait keys the server left out included)
  const d = completeDocument(picked as Partial<InputBody>);
  d.timeseries_stride = 1;
  return d;
}

/**
 * The step to show: the one in the URL if the student may open it, else the server's next step
 * (the first not done), else the last one.
 */
export function resumeStep(urlStep: number | null, state: StepState, nextStep: number): StepId {
  const fallback = STEP_IDS[Math.min(Math.max(nextStep, 1), STEP_IDS.length) - 1];
  if (urlStep === null || urlStep < 1 || urlStep > STEP_IDS.length) return fallback;
  const want = STEP_IDS[urlStep - 1];
  return canOpen({ ...state, current: fallback }, want) ? want : fallback;
}

// --- the browser's storage ----------------------------------------------------------------------

const TOKEN = (id: string) => `quadlab.attempt_token.${id}`;
const DRAFT = (id: string) => `quadlab.draft.${id}`;
const GUEST_LIST = "quadlab.guest_attempts";

/** Keep a guest's attempt token (and the attempt in the browser's list of guest attempts). */
export function saveAttemptToken(storage: Storage, id: string, token: string): void {
  storage.setItem(TOKEN(id), token);
  const ids = guestAttempts(storage).filter((x) => x !== id);
  storage.setItem(GUEST_LIST, JSON.stringify([id, ...ids].slice(0, 20)));
}

export const loadAttemptToken = (storage: Storage, id: string): string | null => storage.getItem(TOKEN(id));

export function guestAttempts(storage: Storage): string[] {
  try {
    const v = JSON.parse(storage.getItem(GUEST_LIST) ?? "[]");
    return Array.isArray(v) ? v.filter((x) => typeof x === "string") : [];
  } catch {
    return [];
  }
}

export function saveDraft(storage: Storage, id: string, doc: InputDocument): void {
  try {
    storage.setItem(DRAFT(id), JSON.stringify(doc));
  } catch {
    /* storage full or denied: the server's record still resumes the attempt */
  }
}

export function loadDraft(storage: Storage, id: string): InputDocument | null {
  try {
    const v = JSON.parse(storage.getItem(DRAFT(id)) ?? "null");
    return v && typeof v === "object" ? (v as InputDocument) : null;
  } catch {
    return null;
  }
}
