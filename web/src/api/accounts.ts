// Accounts, sessions, enrolment, classes, the gradebook, the audit and the admin's calls
// (docs/api.md, "Accounts and sessions" onwards). Authentication (cookie + X-CSRF-Token on every
// write) is added in one place, src/api/client.ts.
import { ApiError, request } from "./client";

export type Role = "admin" | "teacher" | "student";
export interface User {
  id: number;
  username: string;
  role: Role;
  display_name: string;
  student_number?: string | null;
  class_code?: string | null;
  disabled?: boolean;
  created_at?: string;
}
export type ReleasePolicy = "after_each_question" | "after_finish" | "after_release";
export type Counting = "first_completed" | "best" | "last";
export interface ClassBrief {
  code: string;
  name: string;
  release_policy: ReleasePolicy;
  opens_at: string | null;
  closes_at: string | null;
  max_attempts: number | null;
  counting: Counting;
  released: boolean;
}
export interface SessionInfo {
  user: User;
  csrf_token: string;
  expires_at?: string;
  class?: ClassBrief | null;
}
export interface EnrolBody {
  join_code: string;
  student_number: string;
  name: string;
  password: string;
}
export interface ClaimBody {
  join_code: string;
  student_number: string;
  claim_code: string;
  password: string;
}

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
export const login = (username: string, password: string) => json<SessionInfo>(request("POST", "/api/session", { username, password }));
export const logout = () => json<void>(request("DELETE", "/api/session"));
export const enrol = (body: EnrolBody) => json<SessionInfo>(request("POST", "/api/enrolments", body));
export const claim = (body: ClaimBody) => json<SessionInfo>(request("POST", "/api/claims", body));

// --- a student's attempts -------------------------------------------------------------------------

export interface AttemptSummary {
  attempt_id: string;
  student_name: string;
  student_number: string;
  status: "in_progress" | "finished" | "abandoned";
  next_step: number;
  runs: number;
  created_at: string;
  finished_at: string | null;
  quiz_points: number | null;
  grade: number | null;
  class_code?: string | null;
}
export const myAttempts = () => json<AttemptSummary[]>(request("GET", "/api/attempts"));

// --- classes ------------------------------------------------------------------------------------

export interface ClassView {
  code: string;
  name: string;
  teacher: string;
  teacher_name: string;
  join_code: string;
  enrolment_open: boolean;
  settings: Record<string, unknown>;
  effective_settings: Record<string, unknown>;
  release_policy: ReleasePolicy;
  released_at: string | null;
  opens_at: string | null;
  closes_at: string | null;
  max_attempts: number | null;
  counting: Counting;
  students: number;
  created_at: string;
}
export type ClassBody = Partial<{
  name: string;
  settings: Record<string, unknown>;
  release_policy: ReleasePolicy;
  opens_at: string | null;
  closes_at: string | null;
  max_attempts: number | null;
  counting: Counting;
  enrolment_open: boolean;
}>;
export interface StudentRow {
  student_number: string;
  name: string;
  username: string;
  claimed: boolean;
  disabled: boolean;
  attempts: number;
  created_at: string;
}
export interface RosterAnswer {
  students: { student_number: string; name: string; status: "created" | "exists"; claim_code: string | null }[];
}

export const listClasses = () => json<ClassView[]>(request("GET", "/api/classes"));
export const createClass = (body: ClassBody & { name: string }) => json<ClassView>(request("POST", "/api/classes", body));
export const getClass = (code: string) => json<ClassView>(request("GET", `/api/classes/${enc(code)}`));
export const updateClass = (code: string, body: ClassBody) => json<ClassView>(request("PATCH", `/api/classes/${enc(code)}`, body));
export const releaseClass = (code: string) => json<ClassView>(request("POST", `/api/classes/${enc(code)}/release`));
export const newJoinCode = (code: string) => json<ClassView>(request("POST", `/api/classes/${enc(code)}/join-code`));
export const classStudents = (code: string) => json<StudentRow[]>(request("GET", `/api/classes/${enc(code)}/students`));
export const importRoster = (code: string, csv: string) =>
  json<RosterAnswer>(request("POST", `/api/classes/${enc(code)}/roster`, csv, { "Content-Type": "text/csv; charset=utf-8" }));
export const resetStudentPassword = (code: string, number: string) =>
  json<{ student_number: string; claim_code: string }>(request("POST", `/api/classes/${enc(code)}/students/${enc(number)}/password-reset`));

// --- gradebook ------------------------------------------------------------------------------------

export interface LastRun {
  status: "completed" | "fell" | "unreachable";
  phase?: string;
  stage?: number;
  t_s?: number;
  leg?: number;
  reason?: string;
}
export interface GradebookRow {
  student_number: string;
  name: string;
  username: string;
  claimed: boolean;
  attempts: number;
  counted_attempt_id: string | null;
  grade: number | null;
  quiz_points: number | null;
  question_points: { position: number; question_id: string; points: number | null }[];
  s_bar: number | null;
  stability_points: number | null;
  last_run: LastRun | null;
  time_used_s: number | null;
}
export interface Gradebook {
  code: string;
  counting: Counting;
  total: number;
  page: number;
  page_size: number;
  questions: number;
  rows: GradebookRow[];
}
export const gradebook = (code: string, query: string) => json<Gradebook>(request("GET", `/api/classes/${enc(code)}/gradebook?${query}`));

// --- a teacher's view of one attempt ----------------------------------------------------------------

export interface StepEvent {
  number: number;
  name: string;
  repeat: number;
  inputs: Record<string, unknown>;
  result: Record<string, unknown> | null;
  client_result?: Record<string, unknown> | null;
  started_at: string;
  ended_at: string;
}
export const attemptEvents = (id: string) => json<StepEvent[]>(request("GET", `/api/attempts/${enc(id)}/events`));
export const runResult = (id: string, runId: number, stride: number, token?: string | null) =>
  json<Record<string, unknown>>(
    request("GET", `/api/attempts/${enc(id)}/runs/${runId}?timeseries_stride=${stride}`, undefined, token ? { "X-Attempt-Token": token } : {}),
  );

// --- admin and audit ------------------------------------------------------------------------------

export const listTeachers = () => json<User[]>(request("GET", "/api/admin/teachers"));
export const createTeacher = (body: { username: string; display_name: string; password: string }) =>
  json<User>(request("POST", "/api/admin/teachers", body));
export const updateTeacher = (username: string, body: { disabled?: boolean; display_name?: string }) =>
  json<User>(request("PATCH", `/api/admin/teachers/${enc(username)}`, body));
export const resetTeacherPassword = (username: string, password: string) =>
  json<User>(request("POST", `/api/admin/teachers/${enc(username)}/password`, { password }));

export interface AuditEvent {
  id: number;
  at: string;
  actor: string;
  role: string;
  action: string;
  class_code: string | null;
  target: string | null;
  details: unknown;
}
export const auditList = (query = "") => json<AuditEvent[]>(request("GET", `/api/audit${query ? `?${query}` : ""}`));
