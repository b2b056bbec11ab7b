// The simulation queue (ilab-x 在线排队提示服务): each simulation request carries a ticket
// (X-Queue-Ticket); while it waits, GET /api/queue?ticket=… gives its place and expected wait.
import { reactive } from "vue";
import { http, type Schemas } from "./client";

export type QueueStatus = Schemas["QueueStatus"];

export const queue = reactive<{ ticket: string | null; status: QueueStatus | null }>({ ticket: null, status: null });

function newTicket(): string {
  const bytes = new Uint8Array(12);
  globalThis.crypto.getRandomValues(bytes);
  return Array.from(bytes, (b) => b.toString(16).padStart(2, "0")).join("");
}

/** Headers of a simulation request, with a fresh ticket that the queue display follows. */
export function ticketHeaders(): Record<string, string> {
  queue.ticket = newTicket();
  queue.status = null;
  return { "x-queue-ticket": queue.ticket };
}

export function ticketDone(): void {
  queue.ticket = null;
  queue.status = null;
}

/** GET /api/queue for the current ticket (null if none or on any error: the display is a hint). */
export async function pollQueue(): Promise<QueueStatus | null> {
  const ticket = queue.ticket;
  if (!ticket) return null;
  try {
    const { data } = await http.GET("/api/queue", { params: { query: { ticket } } });
    if (queue.ticket === ticket) queue.status = data ?? null;
    return data ?? null;
  } catch {
    return null;
  }
}
