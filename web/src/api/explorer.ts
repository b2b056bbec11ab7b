// The design explorer endpoints (docs/api.md "Design explorer"): the ranking of every layout of a
// design, for a finished attempt (a guest's token or the session) or a class design (the teacher's session).
import { http, toError } from "./client";
import type { AttemptInfo } from "./index";
import type { components } from "../model/generated/openapi";

/** The design a teacher types (the SPEC §2.1 input document as the server reads it). */
export type DesignBody = components["schemas"]["InputDocument"];

type Schemas = components["schemas"];
/** One distinct layout of the ranking (OpenAPI's `ExplorerRow`). */
export type ExplorerRow = Schemas["ExplorerRow"];
/** The explorer view (OpenAPI's `ExplorerView`, from service/schemas.py). */
export type ExplorerView = Schemas["ExplorerView"];

/** GET /api/attempts/{id}/explorer (409 until the attempt is finished). */
export async function attemptExplorer(a: AttemptInfo): Promise<ExplorerView> {
  const { data, error, response } = await http.GET("/api/attempts/{attempt_id}/explorer", {
    params: { path: { attempt_id: a.id } },
    headers: a.token ? { "X-Attempt-Token": a.token } : {},
  });
  if (!response.ok || !data) throw toError(response.status, error);
  return data;
}

/** POST /api/classes/{code}/explorer: a teacher's view of a design of the class. */
export async function classExplorer(code: string, doc: DesignBody): Promise<ExplorerView> {
  const { data, error, response } = await http.POST("/api/classes/{code}/explorer", {
    params: { path: { code } },
    body: doc,
  });
  if (!response.ok || !data) throw toError(response.status, error);
  return data;
}
