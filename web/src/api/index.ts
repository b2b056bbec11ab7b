// The one place the front end talks to the service (JSON API under /api), through the client
// generated from the OpenAPI schema.
import { ApiError, http, toError, unwrap, type Schemas } from "./client";
import { ACCEPT_COLUMNS, readBody } from "./columns";
import { ticketDone, ticketHeaders } from "./queue";
import { completeDocument, type InputBody, type InputDocument } from "../model/document";
import type { paths } from "../model/generated/openapi";
import type { ResultDoc } from "../model/result";
import type { FieldError } from "../model/validate";

export { ApiError };
export type Question = Schemas["QuestionView"];
export type AnswerResult = Schemas["AnswerResult"];
export type AttemptState = Schemas["AttemptState"];
export type RunResponse = Omit<Schemas["RunResponse"], "result"> & { result: ResultDoc };
export type ReturnTo = Schemas["ReturnTo"];
export type RunHint = Schemas["RunHint"];
export type HintAdvice = Schemas["HintAdvice"];

/** An attempt: a guest's carries its token, an enrolled student's is authorised by the session. */
export interface AttemptInfo {
  id: string;
  token: string | null;
}

// a guest's token, else nothing (the session cookie authorises the student's own attempt)
const hdr = (a: AttemptInfo): { "x-attempt-token"?: string } => (a.token ? { "x-attempt-token": a.token } : {});

/**
 * POST /api/simulations: the result document, or the field errors of an invalid input (422).
 * Asks for the compact plot view (docs/api.md; `extensions.timeseries` is not sent).
 */
export async function simulate(doc: InputDocument): Promise<{ result: ResultDoc } | { errors: FieldError[] }> {
  const { data, error, response } = await http
    .POST("/api/simulations", {
      body: doc,
      headers: { ...ticketHeaders(), Accept: ACCEPT_COLUMNS },
      parseAs: "arrayBuffer",
    })
    .finally(ticketDone);
  if (response.status === 422 && error && "errors" in (error as object)) {
    return { errors: (error as { errors: FieldError[] }).errors };
  }
  if (!response.ok || !data) throw toError(response.status, error);
  return { result: readBody<ResultDoc>(data, response) };
}

/** POST /api/attempts: a guest's (name and number, no class) or the logged-in student's (their class). */
export async function createAttempt(
  body: { class_code: string } | { student_name: string; student_number: string; class_code: null },
): Promise<AttemptInfo & { state: Schemas["AttemptCreated"] }> {
  const s = await unwrap(http.POST("/api/attempts", { body: body as Schemas["AttemptCreate"] }));
  return { id: s.attempt_id, token: s.attempt_token ?? null, state: s };
}

export const getAttempt = (a: AttemptInfo) =>
  unwrap(http.GET("/api/attempts/{attempt_id}", { params: { path: { attempt_id: a.id }, header: hdr(a) } }));

export const openStep = (a: AttemptInfo, number: number) =>
  unwrap(
    http.POST("/api/attempts/{attempt_id}/steps/{number}/open", {
      params: { path: { attempt_id: a.id, number }, header: hdr(a) },
    }),
  );

export const saveStep = (
  a: AttemptInfo,
  number: number,
  inputs: Record<string, unknown>,
  result?: Record<string, unknown> | null,
) =>
  unwrap(
    http.PUT("/api/attempts/{attempt_id}/steps/{number}", {
      params: { path: { attempt_id: a.id, number }, header: hdr(a) },
      body: { inputs, result: result ?? null },
    }),
  );

/** POST /api/attempts/{id}/runs: simulate the attempt's saved design (and record the run), compact view. */
export async function runAttempt(a: AttemptInfo, stride: number): Promise<RunResponse | { errors: FieldError[] }> {
  const { data, error, response } = await http
    .POST("/api/attempts/{attempt_id}/runs", {
      params: { path: { attempt_id: a.id }, header: hdr(a) },
      body: { timeseries_stride: stride },
      headers: { ...ticketHeaders(), Accept: ACCEPT_COLUMNS },
      parseAs: "arrayBuffer",
    })
    .finally(ticketDone);
  if (response.status === 422 && error && "errors" in (error as object)) {
    const errs = (error as { errors: FieldError[] }).errors;
    if (errs.every((e) => e.field)) return { errors: errs };
  }
  if (!response.ok || !data) throw toError(response.status, error);
  return readBody<RunResponse>(data, response);
}

export const listQuestions = (a: AttemptInfo) =>
  unwrap(http.GET("/api/attempts/{attempt_id}/questions", { params: { path: { attempt_id: a.id }, header: hdr(a) } }));

export const answerQuestion = (a: AttemptInfo, qid: string, answer: number | string) =>
  unwrap(
    http.POST("/api/attempts/{attempt_id}/questions/{question_id}/answer", {
      params: { path: { attempt_id: a.id, question_id: qid }, header: hdr(a) },
      body: { answer },
    }),
  );

/**
 * GET /api/attempts/{id}/report.pdf: the experiment report typeset by the server (text, formulas and
 * vector plots; points and grade only once released), in the interface's language.
 */
export async function reportPdf(a: AttemptInfo, lang: "zh-CN" | "en"): Promise<Blob> {
  const { data, error, response } = await http.GET("/api/attempts/{attempt_id}/report.pdf", {
    params: { path: { attempt_id: a.id }, query: { lang }, header: hdr(a) },
    parseAs: "blob",
  });
  if (!response.ok || !data) throw toError(response.status, error);
  return data;
}

export const finishAttempt = (a: AttemptInfo) =>
  unwrap(http.POST("/api/attempts/{attempt_id}/finish", { params: { path: { attempt_id: a.id }, header: hdr(a) } }));

export async function shareDesign(doc: InputDocument): Promise<{ code: string }> {
  const { data, error, response } = await http.POST("/api/designs", { body: doc });
  if (!response.ok || !data) throw toError(response.status, error);
  return { code: data.code };
}

export async function loadDesign(code: string): Promise<{ code: string; design: InputDocument }> {
  const d = await unwrap(http.GET("/api/designs/{code}", { params: { path: { code } } }));
  return { code: d.code, design: completeDocument(d.document) };
}

/** The 200 body of POST /api/replays. */
type ReplayResponse = paths["/api/replays"]["post"]["responses"][200]["content"]["application/json"];

/**
 * POST /api/replays: the physics check (issue 11) — the planned gait replayed in MuJoCo. Read as
 * text and parsed here: openapi-fetch's `data` type widens the schema's tuples ([x, y, z], four
 * legs) to plain arrays.
 */
export async function replayDesign(
  input: InputBody,
  options: Record<string, number>,
): Promise<ReplayResponse | { errors: FieldError[] }> {
  const { data, error, response } = await http.POST("/api/replays", {
    body: { input, options },
    parseAs: "text",
  });
  if (response.status === 422 && error && "errors" in (error as object)) {
    return { errors: (error as { errors: FieldError[] }).errors };
  }
  if (!response.ok || !data) throw toError(response.status, error);
  return JSON.parse(data) as ReplayResponse;
}
