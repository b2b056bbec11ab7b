// Who is logged in (GET /api/session), and the calls that change it: log in, enrol, claim a roster
// row, log out. The CSRF token of the session is handed to the API client (src/api/client.ts).
import { reactive } from "vue";
import * as Acc from "../api/accounts";
import { setCsrfToken } from "../api/client";

export const session = reactive<{ user: Acc.User | null; class: Acc.ClassBrief | null; checked: boolean }>({
  user: null,
  class: null,
  checked: false,
});

function take(s: Acc.SessionInfo | null): Acc.User | null {
  setCsrfToken(s?.csrf_token ?? null);
  session.user = s?.user ?? null;
  session.class = s?.class ?? null;
  session.checked = true;
  return session.user;
}

/** Ask the server who is logged in (none: null). */
export async function loadSession(): Promise<Acc.User | null> {
  try {
    return take(await Acc.currentSession());
  } catch {
    return take(null);
  }
}

export async function login(username: string, password: string): Promise<Acc.User | null> {
  return take(await Acc.login(username, password));
}

export async function enrol(body: Acc.EnrolBody): Promise<Acc.User | null> {
  return take(await Acc.enrol(body));
}

export async function claim(body: Acc.ClaimBody): Promise<Acc.User | null> {
  return take(await Acc.claim(body));
}

export async function logout(): Promise<void> {
  try {
    await Acc.logout();
  } finally {
    take(null);
  }
}

export const role = (): Acc.Role | null => session.user?.role ?? null;
