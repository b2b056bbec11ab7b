// The one list of unit labels of the front end (STYLE §4). Keys follow the SPEC §6 suffixes.
export const UNITS = {
  mm: "mm",
  mm2: "mm²",
  deg: "°",
  kg: "kg",
  s: "s",
  N: "N",
  Nm: "N·m",
  mps2: "m/s²",
  mm_s2: "mm/s²",
  kg_m3: "kg/m³",
  none: "",
} as const;

export type UnitKey = keyof typeof UNITS;

/** Unit key of a SPEC §6 field name, from its suffix (`length_mm` -> "mm"). */
export function unitOfKey(key: string): UnitKey {
  const suffixes: [string, UnitKey][] = [
    ["_mm_s2", "mm_s2"],
    ["_mm2", "mm2"],
    ["_mps2", "mps2"],
    ["_Nm", "Nm"],
    ["_mm", "mm"],
    ["_deg", "deg"],
    ["_kg", "kg"],
    ["_N", "N"],
    ["_s", "s"],
  ];
  for (const [suf, unit] of suffixes) if (key.endsWith(suf)) return unit;
  return "none";
}

/** Label of a unit key ("" for dimensionless). */
export function unitLabel(unit: UnitKey): string {
  return UNITS[unit];
}

/** Format a number with a fixed count of significant decimals and its unit label. */
export function formatQuantity(value: number | null | undefined, unit: UnitKey, digits = 2): string {
  if (value === null || value === undefined || !Number.isFinite(value)) return "—";
  const label = UNITS[unit];
  const text = value.toFixed(digits);
  if (!label) return text;
  return unit === "deg" ? `${text}${label}` : `${text} ${label}`;
}

export const DEG = Math.PI / 180;
export const degToRad = (deg: number): number => deg * DEG;
export const radToDeg = (rad: number): number => rad / DEG;
export const mmToM = (mm: number): number => mm / 1000;
export const mToMm = (m: number): number => m * 1000;
