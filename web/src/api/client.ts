// openapi-fetch client over the types generated from the service's OpenAPI schema
// (`npm run gen:api`: openapi.json -> model/generated/openapi.d.ts). No hand-written request types.
//
// The one place that authenticates requests: the session cookie travels by itself (same origin),
// and every write (POST, PUT, PATCH, DELETE) carries the session's CSRF token as X-CSRF-Token
// (the `csrf_token` of POST/GET /api/session, kept here by `setCsrfToken`).
import createClient, { type Middleware } from "openapi-fetch";
import type { components, paths } from "../model/generated/openapi";

export type Schemas = components["schemas"];

let csrfToken: string | null = null;

/** Remember (or forget, null) the session's CSRF token. */
export function setCsrfToken(token: string | null | undefined): void {
  csrfToken = token ?? null;
}
export const getCsrfToken = (): string | null => csrfToken;

const WRITES = new Set(["POST", "PUT", "PATCH", "DELETE"]);

/** Add X-CSRF-Token to a write request's headers when a session token is known (reads unchanged). */
export function addCsrf(method: string, headers: Headers, token: string | null = csrfToken): Headers {
  if (token && WRITES.has(method.toUpperCase()) && !headers.has("X-CSRF-Token")) headers.set("X-CSRF-Token", token);
  return headers;
}

const csrf: Middleware = {
  onRequest({ request }) {
    addCsrf(request.method, request.headers);
    return request;
  },
};

// fetch is looked up at call time (tests replace it)
export const http = createClient<paths>({ baseUrl: "", fetch: (req: Request) => globalThis.fetch(req) });
http.use(csrf);

export class ApiError extends Error {
  constructor(
    public status: number,
    public errors: Schemas["ApiErrorItem"][],
    message: string,
    public message_en: string = message,
  ) {
    super(message);
  }
}

/** The service's refusal `{errors: [{code, field, message, message_en}]}` (or FastAPI's `{detail}`). */
export function toError(status: number, body: unknown): ApiError {
  const errors = (body as { errors?: Schemas["ApiErrorItem"][] } | undefined)?.errors;
  if (Array.isArray(errors) && errors.length) {
    return new ApiError(
      status,
      errors,
      errors.map((e) => e.message).join("；"),
      errors.map((e) => e.message_en).join("; "),
    );
  }
  const text = JSON.stringify(body ?? null);
  return new ApiError(status, [], `HTTP ${status}：${text}`, `HTTP ${status}: ${text}`);
}

/** Throw an ApiError unless the response is OK; return its data (204: undefined). */
export async function unwrap<T>(p: Promise<{ data?: T; error?: unknown; response: Response }>): Promise<T> {
  const { data, error, response } = await p;
  if (!response.ok || (data === undefined && response.status !== 204)) throw toError(response.status, error);
  return data as T;
}

/**
 * A JSON request through the same authentication as `http` (cookie + X-CSRF-Token on writes) for
 * the calls whose body or answer is not JSON-typed in the schema (CSV upload, file download).
 */
export async function request(
  method: string,
  url: string,
  body?: BodyInit | object,
  headers: Record<string, string> = {},
): Promise<Response> {
  const h = addCsrf(method, new Headers(headers));
  let payload: BodyInit | undefined;
  if (body !== undefined && (typeof body === "string" || body instanceof Blob || body instanceof FormData))
    payload = body;
  else if (body !== undefined) {
    payload = JSON.stringify(body);
    h.set("Content-Type", "application/json");
  }
  const response = await globalThis.fetch(url, { method, headers: h, body: payload, credentials: "same-origin" });
  if (!response.ok) {
    let err: unknown = null;
    try {
      err = await response.json();
    } catch {
      /* not JSON */
    }
    throw toError(response.status, err);
  }
  return response;
}
