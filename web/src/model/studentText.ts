// Text that reaches the student (question prompts, options, reference formulas from the server's
// bank) must not cite specification sections: "SPEC §2.5", "§4.26", "(SPEC §2.5, e.g. …)".

const REF = /(?:SPEC\s*)?§\s*\d+(?:\.\d+)*(?:\s*(?:[–—-]|,|and|&)\s*§?\s*\d+(?:\.\d+)*)*/g;

/**
 * Remove specification references from a student-facing string (plain text or KaTeX source),
 * with the punctuation they leave behind: "(SPEC §2.5, e.g. ab)" -> "(e.g. ab)", "x (SPEC §4.1)"
 * -> "x", "SPEC §7: y" -> "y". A bare "SPEC" word is dropped too. Other text is unchanged.
 */
export function stripSpecRefs(text: string): string {
  if (!/SPEC|§/.test(text)) return text;
  return text
    .replace(REF, "\u0000")
    .replace(/\bSPEC\b/g, "\u0000")
    .replace(/\s*\(\s*\u0000\s*\)/g, "") // "(ref)" as a whole
    .replace(/（\s*\u0000\s*）/g, "")
    .replace(/\u0000\s*[,，;；:：]\s*/g, "") // "ref, rest"
    .replace(/\s*[,，;；]\s*\u0000/g, "") // "rest, ref"
    .replace(/\s*\u0000\s*/g, " ")
    .replace(/\(\s+/g, "(")
    .replace(/ {2,}/g, " ")
    .trim();
}
