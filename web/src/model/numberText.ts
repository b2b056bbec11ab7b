// What a number field accepts as typed: a plain decimal number, with a point or a decimal comma
// ("10,5" = 10.5). Anything else ("12abc", "1e1", "1.2.3", "--5") is refused visibly, never
// silently changed (docs/decisions.md, front end).

const PLAIN_DECIMAL = /^[+-]?(\d+([.,]\d*)?|[.,]\d+)$/;

/** The number a field's text stands for; null for an empty field; NaN for text that is not a number. */
export function parseNumberText(text: string): number | null {
  const t = text.trim();
  if (t === "") return null;
  if (!PLAIN_DECIMAL.test(t)) return Number.NaN;
  return Number(t.replace(",", "."));
}
