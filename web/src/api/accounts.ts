// Accounts, sessions, enrolment, classes, the gradebook, the audit and the admin's calls
// (docs/api.md, "Accounts and sessions" onwards). Authentication (cookie + X-CSRF-Token on every
// write) is added in one place, src/api/client.ts.
import { ApiError, request, type Schemas } from "./client";
import type { ResultDoc } from "../model/result";

export type User = Schemas["UserView"];
export type Role = User["role"];
export type SessionInfo = Schemas["SessionView"];
export type ClassBrief = Schemas["ClassBrief"];
export type EnrolBody = Schemas["EnrolBody"];
export type ClaimBody = Schemas["ClaimBody"];
export type AttemptSummary = Schemas["AttemptSummary"];
export type ClassView = Schemas["ClassView"];
export type ClassBody = Schemas["ClassUpdate"];
export type ReleasePolicy = ClassView["release_policy"];
export type Counting = ClassView["counting"];
export type StudentRow = Schemas["StudentRow"];
export type RosterAnswer = Schemas["RosterResult"];
export type Gradebook = Schemas["Gradebook"];
export type GradebookRow = Schemas["GradebookRow"];
export type LastRun = Schemas["LastRun"];
export type StepEvent = Schemas["StepEventView"];
export type AuditEvent = Schemas["AuditEventView"];

const json = async <T>(p: Promise<Response>): Promise<T> => {
  const r = await p;
  return (r.status === 204 ? undefined : await r.json()) as T;
};
const enc = encodeURIComponent;

// --- session ------------------------------------------------------------------------------------

/** GET /api/session: the current session, or null (401). */
export async function currentSession(): Promise<SessionInfo | null> {
  try {
    return await json<SessionInfo>(request("GET", "/api/session"));
  } catch (e) {
    if (e instanceof ApiError && e.status === 401) return null;
    throw e;
  }
}
export const login = (username: string, password: string) =>
  json<SessionInfo>(request("POST", "/api/session", { username, password }));
export const logout = () => json<void>(request("DELETE", "/api/session"));
export const enrol = (body: EnrolBody) => json<SessionInfo>(request("POST", "/api/enrolments", body));
export const claim = (body: ClaimBody) => json<SessionInfo>(request("POST", "/api/claims", body));

// --- a student's attempts -------------------------------------------------------------------------

export const myAttempts = () => json<AttemptSummary[]>(request("GET", "/api/attempts"));

// --- classes ------------------------------------------------------------------------------------

export const listClasses = () => json<ClassView[]>(request("GET", "/api/classes"));
export const createClass = (body: Schemas["ClassCreate"]) => json<ClassView>(request("POST", "/api/classes", body));
export const getClass = (code: string) => json<ClassView>(request("GET", `/api/classes/${enc(code)}`));
export const updateClass = (code: string, body: ClassBody) =>
  json<ClassView>(request("PATCH", `/api/classes/${enc(code)}`, body));
export const releaseClass = (code: string) => json<ClassView>(request("POST", `/api/classes/${enc(code)}/release`));
export const newJoinCode = (code: string) => json<ClassView>(request("POST", `/api/classes/${enc(code)}/join-code`));
export const classAttempts = (code: string, number?: string) =>
  json<AttemptSummary[]>(
    request("GET", `/api/classes/${enc(code)}/attempts${number ? `?student_number=${enc(number)}` : ""}`),
  );
export const classStudents = (code: string) => json<StudentRow[]>(request("GET", `/api/classes/${enc(code)}/students`));
export const importRoster = (code: string, csv: string) =>
  json<RosterAnswer>(
    request("POST", `/api/classes/${enc(code)}/roster`, csv, { "Content-Type": "text/csv; charset=utf-8" }),
  );
export const resetStudentPassword = (code: string, number: string) =>
  json<{ student_number: string; claim_code: string }>(
    request("POST", `/api/classes/${enc(code)}/students/${enc(number)}/password-reset`),
  );

// --- gradebook ------------------------------------------------------------------------------------

export const gradebook = (code: string, query: string) =>
  json<Gradebook>(request("GET", `/api/classes/${enc(code)}/gradebook?${query}`));

// --- a teacher's view of one attempt ----------------------------------------------------------------

export const attemptEvents = (id: string) => json<StepEvent[]>(request("GET", `/api/attempts/${enc(id)}/events`));
/** GET /api/attempts/{id}/runs/{run_id}: a recorded run's result document (SPEC §6). */
export const runResult = (id: string, runId: number, stride: number, token?: string | null) =>
  json<ResultDoc>(
    request(
      "GET",
      `/api/attempts/${enc(id)}/runs/${runId}?timeseries_stride=${stride}`,
      undefined,
      token ? { "X-Attempt-Token": token } : {},
    ),
  );

// --- admin and audit ------------------------------------------------------------------------------

export const listTeachers = () => json<User[]>(request("GET", "/api/admin/teachers"));
export const createTeacher = (body: { username: string; display_name: string; password: string }) =>
  json<User>(request("POST", "/api/admin/teachers", body));
export const updateTeacher = (username: string, body: { disabled?: boolean; display_name?: string }) =>
  json<User>(request("PATCH", `/api/admin/teachers/${enc(username)}`, body));
export const resetTeacherPassword = (username: string, password: string) =>
  json<User>(request("POST", `/api/admin/teachers/${enc(username)}/password`, { password }));

export const auditList = (query = "") => json<AuditEvent[]>(request("GET", `/api/audit${query ? `?${query}` : ""}`));
