// Display tables of SPEC §2 (names, masses, densities, defaults) for the input screens.
// The numbers shown as results always come from the server's simulate (SPEC §6).

export const MATERIALS = {
  steel: { density_kg_m3: 7980, zh: "钢", en: "steel" },
  aluminium_alloy: { density_kg_m3: 2700, zh: "铝合金", en: "aluminium alloy" },
  titanium_alloy: { density_kg_m3: 4730, zh: "钛合金", en: "titanium alloy" },
  plastic: { density_kg_m3: 1300, zh: "塑料", en: "plastic" },
} as const;
export type MaterialKey = keyof typeof MATERIALS;
export const MATERIAL_KEYS = Object.keys(MATERIALS) as MaterialKey[];

export const INSTRUMENTS = {
  camera: { id: 1, mass_kg: 3, zh: "摄像头", en: "camera", icon: "CAM", color: "#0ea5e9" },
  mass_spectrometer: { id: 2, mass_kg: 5, zh: "质谱仪", en: "mass spectrometer", icon: "MS", color: "#a855f7" },
  robotic_arm: { id: 3, mass_kg: 20, zh: "机械臂", en: "robotic arm", icon: "ARM", color: "#f97316" },
  solar_panel: { id: 4, mass_kg: 12, zh: "太阳能电池板", en: "solar panel", icon: "SP", color: "#14b8a6" },
  radio_antenna: { id: 5, mass_kg: 15, zh: "无线电天线", en: "radio antenna", icon: "ANT", color: "#8b5cf6" },
} as const;
export type InstrumentKey = keyof typeof INSTRUMENTS;
export const INSTRUMENT_KEYS = Object.keys(INSTRUMENTS) as InstrumentKey[];

export type SectionType = "rect_solid" | "rect_hollow" | "circ_solid" | "circ_hollow";
export const SECTION_PARAMS: Record<SectionType, readonly (readonly [string, number])[]> = {
  rect_solid: [["a_mm", 30], ["b_mm", 40]],
  rect_hollow: [["a1_mm", 30], ["b1_mm", 40], ["a2_mm", 24], ["b2_mm", 34]],
  circ_solid: [["D_mm", 40]],
  circ_hollow: [["D1_mm", 40], ["D2_mm", 32]],
};
export const SECTION_TYPES = Object.keys(SECTION_PARAMS) as SectionType[];

export const GRAVITY = { moon: 1.62, mars: 3.721, earth: 9.80665 } as const;
export type GravityEnv = keyof typeof GRAVITY | "custom";
export const GRAVITY_ENVS: GravityEnv[] = ["moon", "mars", "earth", "custom"];

export type Trajectory = "rectangle" | "triangle" | "ellipse";
export const TRAJECTORIES: Trajectory[] = ["rectangle", "triangle", "ellipse"];

export const FRAME_THICKNESS_MM = 5; // SPEC §2.4 (fixed, not an input)

/** SPEC §3.4: phase labels in time order. */
export const PHASE_LABELS = ["SU1", "BL", "SU2", "BR", "SU3", "FL", "SU4", "FR"] as const;
