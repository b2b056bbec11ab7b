// openapi-fetch client over the types generated from the service's OpenAPI schema
// (`npm run gen:api`: openapi.json -> schema.d.ts). No hand-written request types.
import createClient from "openapi-fetch";
import type { components, paths } from "./schema";

export type Schemas = components["schemas"];
// fetch is looked up at call time (tests replace it)
export const http = createClient<paths>({ baseUrl: "", fetch: (req: Request) => globalThis.fetch(req) });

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
    return new ApiError(status, errors, errors.map((e) => e.message).join("；"), errors.map((e) => e.message_en).join("; "));
  }
  const text = JSON.stringify(body ?? null);
  return new ApiError(status, [], `HTTP ${status}：${text}`, `HTTP ${status}: ${text}`);
}

/** Throw an ApiError unless the response is OK; return its data. */
export async function unwrap<T>(p: Promise<{ data?: T; error?: unknown; response: Response }>): Promise<T> {
  const { data, error, response } = await p;
  if (!response.ok || data === undefined) throw toError(response.status, error);
  return data;
}
