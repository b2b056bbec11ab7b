// The teacher's two calls, through the client generated from the service's OpenAPI schema.
import { http, unwrap, type Schemas } from "../api/client";

export type ClassCreate = Schemas["ClassCreate"];
export type ClassCreated = Schemas["ClassCreated"];
export type ClassResults = Schemas["ClassResults"];

/** POST /api/classes: the class code and the teacher token (returned this once). */
export const createClass = (body: ClassCreate): Promise<ClassCreated> => unwrap(http.POST("/api/classes", { body }));

/** GET /api/classes/{code}/results with X-Teacher-Token (403: not this class's token, 404: unknown code). */
export const classResults = (code: string, token: string): Promise<ClassResults> =>
  unwrap(
    http.GET("/api/classes/{code}/results", {
      params: { path: { code: code.trim() }, header: { "X-Teacher-Token": token.trim() } },
    }),
  );
